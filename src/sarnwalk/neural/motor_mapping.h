#pragma once
// Premotor signals -> the 19 normalized AMOS II motor commands (Manoonpong et al. 2013, with the
// ranges of the authors' AMOS II v2 controller). Each joint maps its premotor range linearly onto a
// walking range,
//
//   cmd = (m - m_min) / (m_max - m_min) (r_max - r_min) + r_min,   then clipped to [-1, 1],
//
// with the walking ranges in the controller's degrees (common/amos2.h gives deg <-> cmd):
//
//   joint      m range         walking range (deg)             cmd from deg
//   TC front   [-0.91, 0.91]   0 ... 50                        deg / 70
//   TC middle  [-0.91, 0.91]   -30 ... 20                      deg / 60
//   TC hind    [-0.91, 0.91]   -60 ... -10                     deg / 70
//   CTr        [-1, 0.96]      (45 - off_C) ... (75 - off_C)   deg / 75
//   FTi        [-1, 1]         (-130 + off_F) ... (-120 + off_F)  (deg + 75) / 55
//   BJ         given directly as a normalized command (-0.05 = -2.25 deg, the normal position)
//
// off_C and off_F are the searching offsets of a later stage (reflexes): + pushes the leg down and
// extends the tibia. off_T (gap crossing) raises the forward limit of the TC range,
// 0 ... (50 + off_T) deg for a front leg, so the leg reaches further forward. All are zero for
// plain CPG walking.
#include <array>

#include "sarnwalk/common/amos2.h"

namespace sarnwalk::neural {

inline constexpr double kBackboneNormal = -0.05;  // normalized BJ command, -2.25 deg

// a linear map of a premotor range onto a walking range in degrees, and degrees onto commands.
struct JointMap {
  double m_min, m_max;      // premotor range
  double deg_min, deg_max;  // walking range without offsets, deg
  double deg_per_cmd;       // deg per unit command
  double deg_at_zero;       // deg at command 0
};

inline constexpr JointMap kTcFrontMap = {-0.91, 0.91, 0.0, 50.0, 70.0, 0.0};
inline constexpr JointMap kTcMiddleMap = {-0.91, 0.91, -30.0, 20.0, 60.0, 0.0};
inline constexpr JointMap kTcHindMap = {-0.91, 0.91, -60.0, -10.0, 70.0, 0.0};
inline constexpr JointMap kCtrMap = {-1.0, 0.96, 45.0, 75.0, 75.0, 0.0};
inline constexpr JointMap kFtiMap = {-1.0, 1.0, -130.0, -120.0, 55.0, -75.0};

// the premotor signals of all legs, in the order R0, R1, R2, L0, L1, L2.
struct Premotor {
  std::array<double, kNumLegs> tc{};
  std::array<double, kNumLegs> ctr{};
  std::array<double, kNumLegs> fti{};
};

// what the reflexes feed into the motor mapping (zero offsets = plain CPG walking).
struct LegAdaptation {
  std::array<double, kNumLegs> tc_offset_deg{};   // deg; + raises the forward limit of the TC range
  std::array<double, kNumLegs> ctr_offset_deg{};  // deg; + pushes the leg down (searching)
  std::array<double, kNumLegs> fti_offset_deg{};  // deg; + extends the tibia (searching)
  double backbone = kBackboneNormal;              // normalized BJ command
  // the elevator reflex of Manoonpong et al. 2013 (docs/reflexes.md), instead of offsets: a leg
  // with elevator[i] set gets CTr command elevator_ctr_cmd and FTi command elevator_fti_cmd, and
  // its TC motor keeps its previous command (frozen)
  std::array<bool, kNumLegs> elevator{};
  double elevator_ctr_cmd = 1.0;  // normalized (1 = 75 deg, the leg fully up)
  double elevator_fti_cmd = 0.8;  // normalized (-31 deg, the tibia extended)
};

// the command of one joint for premotor value m with the walking range shifted by offset_deg
// (both limits) and its upper limit moved by a further upper_offset_deg.
double MapJoint(const JointMap& map, double m, double offset_deg, double upper_offset_deg = 0.0);

// the TC map of a leg (front, middle or hind).
const JointMap& TcMap(Leg leg);

// all 19 commands, each clipped to [-1, 1]. `out` holds the previous tick's commands (a frozen TC
// keeps its value).
void MapToMotors(const Premotor& premotor, const LegAdaptation& adaptation, MotorCommand& out);

}  // namespace sarnwalk::neural
