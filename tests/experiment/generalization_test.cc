// The generalization experiment: its families, its plan, and the targets its summary checks.
#include "sarnwalk/experiment/generalization.h"

#include <gtest/gtest.h>

#include <set>

namespace sarnwalk::experiment {
namespace {

const ModelProvider kNoModels = [](const std::string&) {
  return std::shared_ptr<const forward_model::LegModels>();
};

const CourseFamily& Family(std::string_view name) {
  for (const auto& f : CourseFamilies()) {
    if (f.name == name) return f;
  }
  throw std::invalid_argument("no family");
}

// the ranges of the families, value by value.
TEST(GeneralizationExperiment, FamiliesSweepTheirRanges) {
  EXPECT_EQ(Family("obstacle-height").values,
            (std::vector<double>{0.04, 0.06, 0.08, 0.10, 0.12, 0.14, 0.15, 0.16, 0.18, 0.20}));
  EXPECT_EQ(Family("gap-width").values.size(), 12u);
  EXPECT_DOUBLE_EQ(Family("gap-width").values.back(), 0.30);
  EXPECT_EQ(Family("two-gap").values, (std::vector<double>{0.05, 0.07, 0.09, 0.11, 0.13, 0.15}));
  EXPECT_EQ(Family("stairs-riser").values, (std::vector<double>{0.04, 0.06, 0.08, 0.10, 0.12}));
  EXPECT_EQ(Family("stairs-tread").values,
            (std::vector<double>{0.15, 0.20, 0.25, 0.30, 0.35, 0.40}));
  for (const char* e : {"rough-e1", "rough-e2.5", "rough-e5", "rough-e7.5", "rough-e10"}) {
    EXPECT_EQ(Family(e).values, (std::vector<double>{0.02, 0.04, 0.06, 0.08, 0.10, 0.12})) << e;
    EXPECT_DOUBLE_EQ(Family(e).target_hi, 0.08) << e;
  }
  std::set<std::string_view> names;
  for (const auto& f : CourseFamilies()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_TRUE(std::is_sorted(f.values.begin(), f.values.end())) << f.name;
  }
}

// family x value x kind (sarn, adaptive-neuron, none) x seed, the course defaults for gait and
// backbone, the swept parameter after the family's fixed ones.
TEST(GeneralizationExperiment, PlansEveryFamilyValueKindAndSeed) {
  ExperimentParams p;
  p.trials = 2;
  const auto plan = FindExperiment("generalization").plan(p, kNoModels);
  size_t values = 0;
  for (const auto& f : CourseFamilies()) values += f.values.size();
  ASSERT_EQ(plan.size(), values * 3 * 2);
  const SweepTrial& first = plan.front();
  EXPECT_EQ(first.id, "obstacle-height_0.04_sarn_1");
  EXPECT_EQ(first.params.course, "obstacle");
  EXPECT_EQ(first.params.course_params, (std::vector<std::string>{"height=0.04"}));
  EXPECT_EQ(first.params.duration, 300.0);
  EXPECT_TRUE(first.params.stop_at_goal);
  EXPECT_EQ(first.params.stall_time, 0.0);  // no stall rule (docs/generalization.md)
  EXPECT_EQ(plan[2].labels.at("forward_model"), "adaptive-neuron");
  EXPECT_EQ(plan[5].labels.at("forward_model"), "none");
  EXPECT_EQ(plan[5].params.seed, 2u);
  std::set<std::string> ids;
  for (const auto& t : plan) {
    EXPECT_TRUE(ids.insert(t.id).second) << t.id;
    EXPECT_EQ(t.params.gait, TrialDefaultsFor(t.params.course).gait);
    if (t.labels.at("family") == "gap-width") {
      EXPECT_EQ(t.params.course_params.front(), "width2=0");
      EXPECT_EQ(t.params.course_params.back(), "width=" + t.labels.at("value"));
    }
    if (t.labels.at("family") == "rough-e7.5") {
      EXPECT_EQ(t.params.course_params,
                (std::vector<std::string>{"elasticity=7.5", "max_height=" + t.labels.at("value")}));
    }
  }
  // a stall time of the configuration reaches every trial
  p.sets = {"stall_time=400"};
  EXPECT_EQ(FindExperiment("generalization").plan(p, kNoModels).back().params.stall_time, 400.0);
  p.sets.clear();
  // a course parameter the families vary is refused, another one is added to every trial
  p.course_params = {"height=0.1"};
  EXPECT_THROW(FindExperiment("generalization").plan(p, kNoModels), UserError);
  p.course_params = {"layer=0.03"};
  EXPECT_EQ(FindExperiment("generalization").plan(p, kNoModels).front().params.course_params,
            (std::vector<std::string>{"height=0.04", "layer=0.03"}));
}

// --family: only the named families, in the list's order; an unknown name is refused with the list;
// an experiment without families refuses the option.
TEST(GeneralizationExperiment, PlansOnlyTheChosenFamilies) {
  ExperimentParams p;
  p.trials = 1;
  p.families = {"stairs-tread", "two-gap"};
  const auto plan = FindExperiment("generalization").plan(p, kNoModels);
  ASSERT_EQ(plan.size(),
            (Family("two-gap").values.size() + Family("stairs-tread").values.size()) * 3);
  EXPECT_EQ(plan.front().labels.at("family"), "two-gap");
  EXPECT_EQ(plan.back().labels.at("family"), "stairs-tread");
  p.families = {"stairs-tred"};
  try {
    FindExperiment("generalization").plan(p, kNoModels);
    FAIL() << "an unknown family was planned";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown family 'stairs-tred'; valid: " + FamilyNames());
  }
  EXPECT_EQ(FamilyNames().substr(0, 33), "obstacle-height, gap-width, two-g");
  EXPECT_NE(FindExperiment("generalization").family_names, nullptr);
  EXPECT_EQ(FindExperiment("behaviours").family_names, nullptr);
}

ConditionSummary Cell(const char* family, double value, const char* kind, int successes) {
  ConditionSummary c;
  c.labels = {{"family", family}, {"value", FamilyValueText(value)}, {"forward_model", kind}};
  c.trials = 10;
  c.successes = successes;
  return c;
}

// obstacle-height, SARN 10 9 8 7 9 8 10 | 4 2 0 by height: 0.10 (7/10) fails the 80 %, the
// largest rise to a harder neighbour is 0.14 -> 0.15 (+0.2, allowed), 0.10 -> 0.12 (+0.2); control
// 2/10 at 0.04 and 0 elsewhere but 5/10 at 0.18 (above SARN's 2/10).
TEST(GeneralizationExperiment, SummaryChecksTheTargets) {
  std::vector<ConditionSummary> cells;
  const int sarn[] = {10, 9, 8, 7, 9, 8, 10, 4, 2, 0};
  const auto& heights = Family("obstacle-height").values;
  for (size_t i = 0; i < heights.size(); ++i) {
    cells.push_back(Cell("obstacle-height", heights[i], "sarn", sarn[i]));
    cells.push_back(Cell("obstacle-height", heights[i], "none", i == 0 ? 2 : i == 8 ? 5 : 0));
  }
  // stairs-tread (harder when shorter): 2/10 at 0.15, 9/10 at 0.20, 10/10 above. From easy (0.40)
  // to hard (0.15) the rates only fall: no dip. Every tread is in the target (up to 0.43): 0.15
  // fails.
  const int tread[] = {2, 9, 10, 10, 10, 10};
  const auto& treads = Family("stairs-tread").values;
  for (size_t i = 0; i < treads.size(); ++i) {
    cells.push_back(Cell("stairs-tread", treads[i], "sarn", tread[i]));
  }
  const auto s = GeneralizationSummary(cells);
  ASSERT_EQ(s["families"].size(), 2u);
  const auto& obstacle = s["families"][0];
  EXPECT_EQ(obstacle["family"], "obstacle-height");
  EXPECT_EQ(obstacle["failing_values"], nlohmann::json::array({0.10}));
  EXPECT_NEAR(obstacle["largest_dip"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(obstacle["below_control_at"], nlohmann::json::array({0.18}));
  EXPECT_FALSE(obstacle["met"]);
  const auto& stairs = s["families"][1];
  EXPECT_EQ(stairs["failing_values"], nlohmann::json::array({0.15}));
  EXPECT_DOUBLE_EQ(stairs["largest_dip"].get<double>(), 0.0);
  EXPECT_TRUE(stairs["largest_dip_at"].is_null());
  EXPECT_EQ(s["families_met"], 0);
  EXPECT_EQ(s["families_total"], 2);
  ConditionSummary unlabelled = cells.front();
  unlabelled.labels.erase(unlabelled.labels.begin());  // no "family"
  EXPECT_THROW(GeneralizationSummary({unlabelled}), std::invalid_argument);
}

// a family that meets everything; a dip of 0.3 fails it; the friction family has no direction,
// so a fall of 0.3 between neighbours counts too.
TEST(GeneralizationExperiment, ADipOfMoreThanTwentyPointsFailsTheFamily) {
  const auto& values = Family("two-gap").values;  // target 0.05-0.11
  const auto summary = [&](std::vector<int> sarn) {
    std::vector<ConditionSummary> cells;
    for (size_t i = 0; i < values.size(); ++i) {
      cells.push_back(Cell("two-gap", values[i], "sarn", sarn[i]));
    }
    return GeneralizationSummary(cells)["families"][0];
  };
  EXPECT_TRUE(summary({10, 10, 9, 8, 5, 3})["met"]);
  const auto dipped = summary({10, 10, 9, 8, 5, 8});  // 0.13 -> 0.15: +0.3
  EXPECT_FALSE(dipped["met"]);
  EXPECT_NEAR(dipped["largest_dip"].get<double>(), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(dipped["largest_dip_at"].get<double>(), 0.13);
  std::vector<ConditionSummary> friction;
  const int rates[] = {9, 9, 9, 6, 6};
  for (size_t i = 0; i < 5; ++i) {
    friction.push_back(Cell("friction", Family("friction").values[i], "sarn", rates[i]));
  }
  const auto f = GeneralizationSummary(friction)["families"][0];
  EXPECT_NEAR(f["largest_dip"].get<double>(), 0.3, 1e-12);
  EXPECT_FALSE(f["met"]);
}

}  // namespace
}  // namespace sarnwalk::experiment

namespace sarnwalk::experiment {
namespace {

// the evaluation seeds 1..N; --tuning: 1000..999+N, in every experiment's plan.
TEST(ExperimentSeeds, TuningRunsTheSeedsFromOneThousand) {
  ExperimentParams e;
  e.trials = 3;
  EXPECT_EQ(TrialSeeds(e), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(TrialSeeds(e, 2), (std::vector<int>{1, 2}));
  e.tuning = true;
  EXPECT_EQ(TrialSeeds(e), (std::vector<int>{1000, 1001, 1002}));
  for (const auto& entry : ExperimentRegistry()) {
    if (entry.labels_of != nullptr) continue;  // sweep: needs a grid
    std::set<std::uint64_t> seeds;
    for (const auto& t : entry.plan(e, kNoModels)) seeds.insert(t.params.seed);
    EXPECT_EQ(*seeds.begin(), 1000u) << entry.name;
    EXPECT_EQ(*seeds.rbegin(), 1002u) << entry.name;
  }
}

}  // namespace
}  // namespace sarnwalk::experiment
