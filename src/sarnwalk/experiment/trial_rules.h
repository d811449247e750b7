#pragma once
// The two rules that end a trial before its duration (trial.h RunTrial applies them after every
// tick, the fall first). With the rear-body centre p = SensorFrame::body_position and its roll and
// pitch from SensorFrame::body_rpy:
//   fall     |roll| > fall_tilt or |pitch| > fall_tilt (tipped over), or
//            p_z < p_z(start) - fall_drop - drop_allowance (fell off a platform or into a gap;
//            drop_allowance: how far the course's walkable ground goes below the start,
//            sim::CourseWorld). The trial ends at the fall.
//   goal     sim::ReachedGoal: p_x >= goal_x (the course's goal line), or, on a course with an exit
//            square (CourseWorld::exit_half_size > 0, rough), p out of that square on any side;
//            and p_z >= CourseWorld::goal_min_z (on top of an obstacle or the stairs). A trial
//            succeeds at its first tick at the goal (no fall came before: a fall ends it).
#include <string>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/sim/world.h"

namespace sarnwalk::experiment {

class FallRule {
 public:
  // fall_tilt in deg, fall_drop in m, the start height p_z(start) and the course's drop allowance
  // in m.
  FallRule(double fall_tilt_deg, double fall_drop, double start_z, double drop_allowance);
  // "" if `frame` is no fall; else why: "fell: body tilt beyond <fall_tilt> deg" or "fell: body
  // dropped more than <fall_drop> m below its start height".
  std::string Check(const SensorFrame& frame) const;

 private:
  double tilt_deg_, tilt_limit_;  // deg, rad
  double drop_, min_z_;           // m
};

inline bool AtGoal(const sim::CourseWorld& world, const SensorFrame& frame) {
  const auto& p = frame.body_position;
  return sim::ReachedGoal(world, p[0], p[1], p[2]);
}

}  // namespace sarnwalk::experiment
