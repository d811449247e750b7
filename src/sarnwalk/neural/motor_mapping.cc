#include "sarnwalk/neural/motor_mapping.h"

#include <algorithm>

namespace sarnwalk::neural {

double MapJoint(const JointMap& map, double m, double offset_deg, double upper_offset_deg) {
  const double deg = (m - map.m_min) / (map.m_max - map.m_min) *
                         (map.deg_max + upper_offset_deg - map.deg_min) +
                     map.deg_min + offset_deg;
  return std::clamp((deg - map.deg_at_zero) / map.deg_per_cmd, -1.0, 1.0);
}

const JointMap& TcMap(Leg leg) {
  switch (LegPosition(leg)) {
    case 0: return kTcFrontMap;
    case 1: return kTcMiddleMap;
    default: return kTcHindMap;
  }
}

void MapToMotors(const Premotor& premotor, const LegAdaptation& adaptation, MotorCommand& out) {
  for (int i = 0; i < kNumLegs; ++i) {
    const Leg leg = static_cast<Leg>(i);
    if (adaptation.elevator[i]) {  // TC frozen, CTr and FTi set
      out[CtrMotor(leg)] = std::clamp(adaptation.elevator_ctr_cmd, -1.0, 1.0);
      out[FtiMotor(leg)] = std::clamp(adaptation.elevator_fti_cmd, -1.0, 1.0);
      continue;
    }
    out[TcMotor(leg)] = MapJoint(TcMap(leg), premotor.tc[i], 0.0, adaptation.tc_offset_deg[i]);
    // CTr: the offset lowers the range (45 - off ... 75 - off).
    out[CtrMotor(leg)] = MapJoint(kCtrMap, premotor.ctr[i], -adaptation.ctr_offset_deg[i]);
    out[FtiMotor(leg)] = MapJoint(kFtiMap, premotor.fti[i], adaptation.fti_offset_deg[i]);
  }
  out[kBJ] = std::clamp(adaptation.backbone, -1.0, 1.0);
}

}  // namespace sarnwalk::neural
