#pragma once
// The AMOS II joint table: how a normalized motor command m in [-1, 1] (common/amos2.h) maps onto
// the MuJoCo joint angle q of models/amos2.xml, and the servo constants of each joint: the ranges
// and servo gains of lpzrobots' AMOS II v2 model, the simulator of the original work
// (docs/model.md, docs/parameters.md).
//
//   q = (offset + scale * m) * pi / 180         (rad; linear, so the angle sensor is its inverse)
//   m = (q * 180 / pi - offset) / scale
//
//   joint          scale (deg)  offset (deg)  range (deg)    P (N m)  damp
//   TC front/hind  70           0             [-70, 70]      26.75    0
//   TC middle      60           0             [-60, 60]      26.75    0
//   CTr            75           0             [-75, 75]      26.75    0
//   FTi            55           -75           [-130, -20]    26.75    0.01
//   BJ             45           0             [-45, 45]      80.26    0
//
// Signs (+ = protraction, femur up, tibia extension, front segment up) are built into the joint
// axes of the model file, mirrored left/right, so one table serves all six legs.
#include <array>
#include <numbers>

#include "sarnwalk/common/amos2.h"

namespace sarnwalk::sim {

struct JointSpec {
  double scale_deg;   // deg per unit of normalized command
  double offset_deg;  // deg, joint angle at m = 0
  double power;       // N m, servo torque limit P
  double damp;        // tanh offset of the torque cap (lpzrobots "damping")

  double range_rad() const { return 2.0 * scale_deg * std::numbers::pi / 180.0; }  // rad, max - min
  double ToAngle(double m) const { return (offset_deg + scale_deg * m) * std::numbers::pi / 180.0; }
  double ToNormalized(double q) const {
    return (q * 180.0 / std::numbers::pi - offset_deg) / scale_deg;
  }
};

inline constexpr JointSpec kTcOuter{70.0, 0.0, 26.75, 0.0};   // TC of front and hind legs
inline constexpr JointSpec kTcMiddle{60.0, 0.0, 26.75, 0.0};  // TC of middle legs
inline constexpr JointSpec kCtr{75.0, 0.0, 26.75, 0.0};
inline constexpr JointSpec kFti{55.0, -75.0, 26.75, 0.01};
inline constexpr JointSpec kBackbone{45.0, 0.0, 80.26, 0.0};

// the spec of each motor, in the AMOS II motor order.
constexpr JointSpec SpecOf(Motor motor) {
  if (motor == kBJ) return kBackbone;
  if (motor >= kFR0) return kFti;
  if (motor >= kCR0) return kCtr;
  return LegPosition(static_cast<Leg>(motor)) == 1 ? kTcMiddle : kTcOuter;
}

// the standing posture (normalized): the stance end of the walking ranges of
// neural/motor_mapping.h (CTr at 45 deg up = 0.6; FTi -0.9 = -124.5 deg, the middle of its walking
// range, so the tibia points 79.5 deg below horizontal), TC and BJ at 0.
constexpr MotorCommand StandingCommand() {
  MotorCommand c{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c[TcMotor(static_cast<Leg>(leg))] = 0.0;
    c[CtrMotor(static_cast<Leg>(leg))] = 0.6;
    c[FtiMotor(static_cast<Leg>(leg))] = -0.9;
  }
  c[kBJ] = 0.0;
  return c;
}

}  // namespace sarnwalk::sim
