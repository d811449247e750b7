#pragma once
// The rules that end a trial before its duration (trial.h RunTrial applies them after every tick,
// the fall first, then the goal, then the stall). With the rear-body centre
// p = SensorFrame::body_position and its roll and pitch from SensorFrame::body_rpy:
//   fall     |roll| > fall_tilt or |pitch| > fall_tilt (tipped over), or
//            p_z < p_z(start) - fall_drop - drop_allowance (fell off a platform or into a gap;
//            drop_allowance: how far the course's walkable ground goes below the start,
//            sim::CourseWorld). The trial ends at the fall.
//   goal     sim::ReachedGoal: p_x >= goal_x (the course's goal line), or, on a course with an exit
//            square (CourseWorld::exit_half_size > 0, rough), p out of that square on any side;
//            and p_z >= CourseWorld::goal_min_z (on top of an obstacle or the stairs). A trial
//            succeeds at its first tick at the goal (no fall came before: a fall ends it).
//   stall    (only if stall_time > 0, and only before the goal) no progress for stall_time s.
//            Progress is a new best, by at least stall_progress, of either
//              g = p_x                                  (goal line), or
//              g = max(|p_x - x_start|, |p_y - y_start|) (exit square: the distance to leave it),
//            or of the height p_z (a climb raises the body before it moves it forward). Each
//            measure keeps its own best; the clock restarts at the start and at every new best.
//            The trial ends unsuccessful, not a fall: a time-out that comes early. It saves the
//            simulated time of a robot stuck in front of a face or on an edge, at the price of
//            the successes that come after a longer standstill (measured on the generalization
//            experiment: docs/generalization.md, "Stalls, tried and left off"; off by default).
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

class StallRule {
 public:
  // stall_time in s (0: never a stall), stall_progress in m; the course's world and the start.
  StallRule(double stall_time, double stall_progress, const sim::CourseWorld& world,
            const SensorFrame& start);
  // "" while the robot makes progress; else why it stalled: "stalled: no progress of
  // <stall_progress> m for <stall_time> s". Call once per tick, in order.
  std::string Check(const SensorFrame& frame);

 private:
  double GoalMeasure(const SensorFrame& frame) const;

  double time_, progress_;    // s, m
  double start_x_, start_y_;  // m
  bool square_;               // an exit square (else a goal line)
  double best_g_, best_z_;    // m, the best of each measure so far
  double since_;              // s, time of the last new best
};

inline bool AtGoal(const sim::CourseWorld& world, const SensorFrame& frame) {
  const auto& p = frame.body_position;
  return sim::ReachedGoal(world, p[0], p[1], p[2]);
}

}  // namespace sarnwalk::experiment
