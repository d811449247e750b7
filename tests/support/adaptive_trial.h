#pragma once
// Adaptive-controller trials for the behaviour tests: a course with its defaults
// (experiment::TrialDefaultsFor), ending at the goal, with the cached default SARN forward models
// (in $XDG_CACHE_HOME/sarnwalk, which CTest sets to build/test-cache; trained first if missing)
// or without any.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"
#include "support/robot.h"

namespace sarnwalk::testing {

struct AdaptiveRun {
  std::string course;
  std::vector<std::string> course_params;
  double duration = 300.0;   // s
  bool fixed_start = false;  // the course's own start, as the paper's fixed start position (no
                             // seeded shift and turn; the seeded starts give the statistics)
};

inline experiment::TrialResult RunAdaptive(const AdaptiveRun& run, const std::string& forward_model,
                                           int seed = 1) {
  experiment::TrialParams p = experiment::TrialDefaultsFor(run.course);
  p.course_params = run.course_params;
  p.controller = "adaptive";
  p.forward_model = forward_model;
  p.seed = static_cast<std::uint64_t>(seed);
  p.duration = run.duration;
  p.stop_at_goal = true;
  if (run.fixed_start) p.start_shift = p.start_yaw_spread = 0.0;
  if (forward_model != "none") p.models = experiment::LoadOrTrainModels("sarn", "", RobotXml());
  return experiment::RunTrial(p, RobotXml());
}

struct Successes {
  int sarn = 0, none = 0;              // trials that reached the goal
  int sarn_falls = 0, none_falls = 0;  // trials that ended in a fall
};

// seeds 1..n of `run` with the SARN forward models and without: every trial runs to its end
// (status ok); one line per seed; the successes and falls of each condition.
inline Successes CompareOverSeeds(const AdaptiveRun& run, int n) {
  Successes s;
  for (int seed = 1; seed <= n; ++seed) {
    const experiment::TrialResult sarn = RunAdaptive(run, "sarn", seed);
    const experiment::TrialResult none = RunAdaptive(run, "none", seed);
    EXPECT_EQ(sarn.status, "ok") << "seed " << seed << ": " << sarn.reason;
    EXPECT_EQ(none.status, "ok") << "seed " << seed << ": " << none.reason;
    const auto outcome = [](const experiment::TrialResult& r) {
      return r.success ? "ok" : r.fell ? "fell" : "--";
    };
    std::printf("%s seed %d  sarn %s %.1f s  none %s %.1f s (%.2f m)%s\n", run.course.c_str(),
                seed, outcome(sarn), sarn.traverse_time_s, outcome(none), none.traverse_time_s,
                none.distance_m, sarn.fell ? ("  sarn " + sarn.reason).c_str() : "");
    s.sarn += sarn.success;
    s.none += none.success;
    s.sarn_falls += sarn.fell;
    s.none_falls += none.fell;
  }
  return s;
}

}  // namespace sarnwalk::testing
