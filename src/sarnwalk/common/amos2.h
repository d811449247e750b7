#pragma once
// The AMOS II sensor/motor interface: what the controller gets and returns each control tick.
// The controller never sees MuJoCo and the simulator never sees the controller's internals; the same
// controller could drive the real robot through these two structs.
//
// Motor order (lpzrobots amosiisensormotordefinition.h): TR0..TR2, TL0..TL2, CR0..CR2, CL0..CL2,
// FR0..FR2, FL0..FL2, BJ. Index 0 = front, 1 = middle, 2 = hind leg of a side. T = thoraco-coxal
// (TC), C = coxa-trochanteral (CTr), F = femur-tibia (FTi), BJ = backbone joint.
//
// Normalized command m in [-1, 1] and its joint angle (the controller's convention; the simulator maps
// it onto its joints, and at steady state the angle sensor reads back the command):
//   TC front/hind: 70 m deg, TC middle: 60 m deg   (+ = forward, protraction)
//   CTr:           75 m deg                        (+ = femur up, elevation)
//   FTi:           55 m - 75 deg                   (+1 = -20 deg extended, -1 = -130 deg flexed)
//   BJ:            45 m deg                        (+ = front segment tilts up)
#include <array>
#include <cstddef>
#include <string_view>

namespace sarnwalk {

enum Leg : int { kR0, kR1, kR2, kL0, kL1, kL2, kNumLegs };  // R/L, 0 front, 1 middle, 2 hind

enum Motor : int {
  kTR0, kTR1, kTR2, kTL0, kTL1, kTL2,
  kCR0, kCR1, kCR2, kCL0, kCL1, kCL2,
  kFR0, kFR1, kFR2, kFL0, kFL1, kFL2,
  kBJ, kNumMotors
};

inline constexpr std::array<std::string_view, kNumMotors> kMotorNames = {
    "TR0", "TR1", "TR2", "TL0", "TL1", "TL2", "CR0", "CR1", "CR2", "CL0",
    "CL1", "CL2", "FR0", "FR1", "FR2", "FL0", "FL1", "FL2", "BJ"};
inline constexpr std::array<std::string_view, kNumLegs> kLegNames = {"R0", "R1", "R2",
                                                                      "L0", "L1", "L2"};
// the two boxes of the trunk, in SensorFrame::trunk_contact's order.
inline constexpr std::array<std::string_view, 2> kTrunkNames = {"rear", "front"};

// the TC, CTr and FTi motor of a leg.
constexpr Motor TcMotor(Leg leg) { return static_cast<Motor>(static_cast<int>(kTR0) + static_cast<int>(leg)); }
constexpr Motor CtrMotor(Leg leg) { return static_cast<Motor>(static_cast<int>(kCR0) + static_cast<int>(leg)); }
constexpr Motor FtiMotor(Leg leg) { return static_cast<Motor>(static_cast<int>(kFR0) + static_cast<int>(leg)); }
constexpr bool IsLeft(Leg leg) { return leg >= kL0; }
constexpr int LegPosition(Leg leg) { return leg % 3; }  // 0 front, 1 middle, 2 hind

// 19 normalized joint commands in [-1, 1], in the motor order above.
using MotorCommand = std::array<double, kNumMotors>;

// one control tick's sensor readings, in the AMOS II order.
struct SensorFrame {
  double time = 0.0;                              // s since the start of the trial
  std::array<double, kNumMotors> joint_angle{};   // normalized like MotorCommand, [-1, 1]
  std::array<double, kNumLegs> foot_contact{};    // [0, 1]: 0 = no contact, 1 = full stance load
  std::array<double, 2> front_range{};            // [0, 1] right (FR_us), left (FL_us); 1 = near
  std::array<double, kNumLegs> leg_ir{};          // [0, 1] per leg; 1 = near, 0 = nothing in range
                                                  // (or not cast: sim::SensorOptions)
  std::array<double, 2> trunk_contact{};          // [0, 1] rear, front trunk box; 1 = touches the
                                                  // ground (own addition: AMOS II has no such
                                                  // sensor; a bump switch under each box would do)
  std::array<double, 3> body_rpy{};               // rad: roll, pitch (+ = nose up), yaw
  std::array<double, 3> body_position{};          // m, world frame (simulation only)
};

// checks the sensors (joint angles finite; foot contacts, range sensors, leg IR and trunk contacts
// in [0, 1]); throws UserError naming the first bad one and its range, e.g.
// "sensor foot_contact R0 must be in [0, 1], got nan". Controllers call it on what they read.
void CheckSensorFrame(const SensorFrame& frame);

}  // namespace sarnwalk
