#include "sarnwalk/control/behaviour.h"

namespace sarnwalk::control {

Behaviour BehaviourOf(const AutonomousParams& p, Terrain t) {
  switch (t) {
    case Terrain::kStep:
      return {p.step_gait, ParseBackboneMode(p.step_backbone)};
    case Terrain::kGap:
      return {p.gap_gait, ParseBackboneMode(p.gap_backbone)};
    case Terrain::kRough:
      return {p.rough_gait, ParseBackboneMode(p.rough_backbone)};
    case Terrain::kFlat:
    case Terrain::kCount:
      break;
  }
  return {p.flat_gait, ParseBackboneMode(p.flat_backbone)};
}

}  // namespace sarnwalk::control
