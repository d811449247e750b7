// The gap-width experiment: its plan, and the widest width its summary reads from the conditions.
#include <gtest/gtest.h>

#include <cstdio>

#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/experiment/gap_width.h"

namespace sarnwalk::experiment {
namespace {

// 3 kinds (none, sarn, adaptive-neuron) x 11 widths (0.10, 0.12, ..., 0.30) x N seeds, on the
// single gap of the gap course with its own defaults (gait, backbone), each trial ending at the
// goal.
TEST(GapWidthExperiment, PlansEveryKindWidthAndSeed) {
  ExperimentParams p;
  p.trials = 2;
  const ModelProvider none = [](const std::string&) {
    return std::shared_ptr<const forward_model::LegModels>();
  };
  const auto plan = FindExperiment("gap-width").plan(p, none);
  ASSERT_EQ(plan.size(), 3u * 11u * 2u);
  const char* kinds[] = {"none", "sarn", "adaptive-neuron"};
  for (size_t i = 0; i < plan.size(); ++i) {
    const size_t kind = i / 22, width = (i / 2) % 11, seed = i % 2 + 1;
    char w[8];
    std::snprintf(w, sizeof w, "0.%02d", static_cast<int>(10 + 2 * width));
    const SweepTrial& t = plan[i];
    EXPECT_EQ(t.labels.at("forward_model"), kinds[kind]) << i;
    EXPECT_EQ(t.labels.at("width"), w) << i;
    EXPECT_EQ(t.params.seed, seed) << i;
    EXPECT_EQ(t.params.course, "gap");
    EXPECT_EQ(t.params.forward_model, kinds[kind]);
    EXPECT_EQ(t.params.course_params,
              (std::vector<std::string>{std::string("width=") + w, "width2=0"}));
    EXPECT_EQ(t.params.duration, 90.0);
    EXPECT_TRUE(t.params.stop_at_goal);
    EXPECT_EQ(t.params.gait, TrialDefaultsFor("gap").gait);
    EXPECT_EQ(t.id, std::string("gap_") + kinds[kind] + "_w" + w + "_" + std::to_string(seed));
  }
  EXPECT_EQ(plan.front().labels.at("width"), "0.10");
  EXPECT_EQ(plan.back().labels.at("width"), "0.30");
  p.duration = 5;
  EXPECT_EQ(FindExperiment("gap-width").plan(p, none)[0].params.duration, 5.0);
}

ConditionSummary Cell(const char* kind, const char* width, int successes) {
  ConditionSummary c;
  c.labels = {{"forward_model", kind}, {"width", width}};
  c.trials = 10;
  c.successes = successes;
  return c;
}

// sarn: 10, 9, 8, 3 of 10 at 0.10-0.16: widest 0.14 (8 >= 0.8 x 10), every narrower too.
// none: 8, 5, 9 at 0.10-0.14: widest 0.14, but 0.12 fell short. an: never 8: null.
TEST(GapWidthExperiment, SummaryGivesTheWidestWidthCrossedInFourFifths) {
  const auto j =
      GapWidthSummary({Cell("sarn", "0.10", 10), Cell("sarn", "0.12", 9), Cell("sarn", "0.14", 8),
                       Cell("sarn", "0.16", 3), Cell("none", "0.10", 8), Cell("none", "0.12", 5),
                       Cell("none", "0.14", 9), Cell("an", "0.10", 7)});
  EXPECT_EQ(j["criterion"], 0.8);
  const auto& m = j["forward_models"];
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0]["forward_model"], "sarn");
  EXPECT_DOUBLE_EQ(m[0]["widest_width_m"].get<double>(), 0.14);
  EXPECT_TRUE(m[0]["every_narrower"]);
  EXPECT_DOUBLE_EQ(m[0]["share_of_trunk"].get<double>(), 0.14 / 0.43);
  EXPECT_DOUBLE_EQ(m[0]["share_of_leg_span"].get<double>(), 0.14 / 0.34);
  EXPECT_EQ(m[1]["forward_model"], "none");
  EXPECT_DOUBLE_EQ(m[1]["widest_width_m"].get<double>(), 0.14);
  EXPECT_FALSE(m[1]["every_narrower"]);
  EXPECT_TRUE(m[2]["widest_width_m"].is_null());
  EXPECT_FALSE(m[2]["every_narrower"]);
}

}  // namespace
}  // namespace sarnwalk::experiment
