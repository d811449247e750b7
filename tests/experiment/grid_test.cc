#include "sarnwalk/experiment/grid.h"

#include <gtest/gtest.h>

#include "sarnwalk/experiment/experiments.h"
#include "support/user_error.h"

namespace sarnwalk::experiment {
namespace {

using testing::ErrorOf;

TEST(Grid, ParsesTrialKeysAndCourseParameters) {
  const auto axes = ParseGrid({"reflex.rule=dead-band,dasgupta2015", "course.width=0.1,0.2,0.3"},
                              {"sim.max_velocity=100"}, {"friction=2"});
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(axes[0].key, "reflex.rule");
  EXPECT_FALSE(axes[0].course);
  EXPECT_EQ(axes[0].name, "reflex.rule");
  EXPECT_EQ(axes[0].values, (std::vector<std::string>{"dead-band", "dasgupta2015"}));
  EXPECT_EQ(axes[1].key, "course.width");
  EXPECT_TRUE(axes[1].course);
  EXPECT_EQ(axes[1].name, "width");
  EXPECT_EQ(axes[1].values.size(), 3u);
}

TEST(Grid, TheCrossProductVariesTheFirstAxisSlowest) {
  const auto axes = ParseGrid({"a=1,2", "course.b=x,y,z"}, {}, {});
  const auto points = GridPoints(axes);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0], (std::vector<std::string>{"1", "x"}));
  EXPECT_EQ(points[2], (std::vector<std::string>{"1", "z"}));
  EXPECT_EQ(points[3], (std::vector<std::string>{"2", "x"}));
  EXPECT_EQ(points[5], (std::vector<std::string>{"2", "z"}));
  EXPECT_EQ(GridPoints({}), (std::vector<std::vector<std::string>>{{}}));
}

TEST(Grid, BadAxesAreRefusedNamingTheValue) {
  const std::pair<std::vector<std::string>, const char*> bad[] = {
      {{"width"}, "--grid 'width' must be KEY=v1,v2,..."},
      {{"=1,2"}, "must be KEY=v1,v2"},
      {{"seed=1,2"}, "--grid key 'seed' cannot be swept"},
      {{"duration=5"}, "--grid key 'duration' cannot be swept"},
      {{"course=gap,flat"}, "--grid key 'course' cannot be swept"},
      {{"course.=1"}, "--grid key 'course.' cannot be swept"},
      {{"a=1,,2"}, "--grid a: value '' must be a non-empty word"},
      {{"a="}, "--grid a: value ''"},
      {{"a=1 2"}, "value '1 2' must be"},
      {{"a=x/y"}, "value 'x/y' must be"},
      {{"a=1,1"}, "--grid a: value '1' repeated"},
      {{"a=1", "a=2"}, "--grid key 'a' repeated"},
      {{"sim.max_velocity=1,2"}, "also given by --set sim.max_velocity=100"},
      {{"course.friction=1,2"}, "also given by --param friction=2"}};
  for (const auto& [specs, message] : bad) {
    const std::string error =
        ErrorOf([&] { ParseGrid(specs, {"sim.max_velocity=100"}, {"friction=2"}); });
    EXPECT_NE(error.find(message), std::string::npos) << specs[0] << ": " << error;
  }
}

// unknown keys and values out of range fail when the plan is made, before any trial runs
TEST(Grid, UnknownKeysAndBadValuesFailBeforeAnyTrial) {
  const auto& sweep = FindExperiment("sweep");
  const ModelProvider none = [](const std::string&) {
    return std::shared_ptr<const forward_model::LegModels>();
  };
  ExperimentParams e;
  e.trials = 1;
  e.course = "gap";
  const std::pair<std::string, const char*> bad[] = {
      {"bogus.key=1", "unknown parameter 'bogus.key'"},
      {"course.nope=1", "course 'gap': unknown parameter 'nope'"},
      {"fall_tilt_deg=5", "fall_tilt_deg"},
      {"forward_model=nothing", "nothing"}};
  for (const auto& [spec, message] : bad) {
    e.grid = {spec};
    const std::string error = ErrorOf([&] { RunExperiment(sweep, e, none, "", {}); });
    EXPECT_NE(error.find(message), std::string::npos) << spec << ": " << error;
  }
  e.course.clear();
  e.grid.clear();
  EXPECT_NE(ErrorOf([&] { RunExperiment(sweep, e, none, "", {}); }).find("needs --course"),
            std::string::npos);
  e.course = "gap";
  EXPECT_NE(ErrorOf([&] {
              RunExperiment(FindExperiment("behaviours"), e, none, "", {});
            }).find("options of `experiment sweep`"),
            std::string::npos);
}

TEST(Grid, ThePlanIsTheCrossProductTimesTheSeeds) {
  ExperimentParams e;
  e.trials = 2;
  e.course = "gap";
  e.grid = {"course.width=0.12,0.2", "forward_model=none,sarn"};
  int asked = 0;
  const ModelProvider models = [&](const std::string& kind) {
    EXPECT_EQ(kind, "sarn");
    ++asked;
    return std::shared_ptr<const forward_model::LegModels>();
  };
  const auto plan = PlanGridSweep(e, models);
  ASSERT_EQ(plan.size(), 8u);
  EXPECT_EQ(plan[0].id, "gap_course.width=0.12_forward_model=none_1");
  EXPECT_EQ(plan[3].id, "gap_course.width=0.12_forward_model=sarn_2");
  EXPECT_EQ(plan[7].labels.at("course.width"), "0.2");
  EXPECT_EQ(plan[7].params.course_params, std::vector<std::string>{"width=0.2"});
  EXPECT_EQ(plan[7].params.forward_model, "sarn");
  EXPECT_EQ(plan[7].params.controller, "adaptive");
  EXPECT_EQ(plan[7].params.seed, 2u);
  EXPECT_EQ(plan[7].params.duration, kGridSweepDuration);
  EXPECT_TRUE(plan[7].params.stop_at_goal);
  EXPECT_EQ(asked, 2);  // once per point with forward models
  EXPECT_EQ(GridLabels(e), (std::vector<std::string>{"course.width", "forward_model"}));
}

}  // namespace
}  // namespace sarnwalk::experiment
