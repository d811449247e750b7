// The statistics of elastic-terrain (elastic_analysis.h) on a hand-made result: two seeds of SARN
// and of the adaptive neuron under the dead-band rule at elasticity 1, and their flat walks.
#include "sarnwalk/experiment/elastic_analysis.h"

#include <gtest/gtest.h>

namespace sarnwalk::experiment {
namespace {

SweepRecord Record(const std::string& course, const std::string& fm, int seed, bool success,
                   double time, double distance, bool fell = false) {
  nlohmann::json s = {{"labels",
                       {{"course", course},
                        {"forward_model", fm},
                        {"reflex_rule", "dead-band"},
                        {"elasticity", "1"}}},
                      {"seed", seed},
                      {"status", "ok"},
                      {"success", success},
                      {"traverse_time_s", success ? nlohmann::json(time) : nlohmann::json()},
                      {"distance_m", distance},
                      {"fell", fell},
                      {"sim_time_s", time},
                      {"goal_x_m", 1.8},
                      {"trial_params", {{"duration", course == "flat" ? 60.0 : 300.0}}}};
  return {course + fm + std::to_string(seed), s, false};
}

ConditionSummary Condition(const std::string& course, const std::string& fm) {
  ConditionSummary c;
  c.labels = {
      {"course", course}, {"forward_model", fm}, {"reflex_rule", "dead-band"}, {"elasticity", "1"}};
  return c;
}

TEST(ElasticAnalysis, CellsAndPairedComparison) {
  ExperimentResult r;
  r.name = "elastic-terrain";
  r.records = {Record("rough", "sarn", 1, true, 60, 1.5),
               Record("rough", "sarn", 2, false, 20, 0.3, true),
               Record("flat", "sarn", 1, false, 60, 3.0),
               Record("rough", "adaptive-neuron", 1, true, 80, 1.5),
               Record("rough", "adaptive-neuron", 2, false, 300, 1.0),
               Record("flat", "adaptive-neuron", 1, false, 60, 2.4)};
  r.conditions = {Condition("rough", "sarn"), Condition("flat", "sarn"),
                  Condition("rough", "adaptive-neuron"), Condition("flat", "adaptive-neuron")};
  const nlohmann::json a = ElasticAnalysisJson(r);
  const nlohmann::json& sarn = a["conditions"][0];
  EXPECT_EQ(sarn["falls"], 1);
  EXPECT_EQ(sarn["timeouts"], 0);
  EXPECT_TRUE(sarn["registry_pairing"].get<bool>());
  EXPECT_DOUBLE_EQ(sarn["flat_speed_m_s"].get<double>(), 0.05);
  // 60 s for the 1.8 m out of the patch, which take 1.8 / 0.05 = 36 s on flat ground
  EXPECT_DOUBLE_EQ(sarn["relative_time"].get<double>(), 60.0 / 36.0);
  // the fall at 20 s leaves the risk set, so the one trial left succeeds at 60 s: S = 0 from
  // there, RMST = 60
  EXPECT_DOUBLE_EQ(sarn["rmst_s"].get<double>(), 60.0);
  const nlohmann::json& an = a["conditions"][2];
  EXPECT_EQ(an["timeouts"], 1);
  EXPECT_FALSE(an["registry_pairing"].get<bool>());
  EXPECT_DOUBLE_EQ(a["conditions"][3]["flat_speed_m_s"].get<double>(), 0.04);
  ASSERT_EQ(a["comparisons"].size(), 1u);  // dead-band at e = 1 only
  const nlohmann::json& c = a["comparisons"][0];
  EXPECT_EQ(c["reflex_rule"], "dead-band");
  EXPECT_DOUBLE_EQ(c["ratio_of_means"].get<double>(), 0.75);
  EXPECT_EQ(c["sarn_faster"], 1);  // seed 1: 60 < 80; seed 2: both failed, 300 = 300
  EXPECT_EQ(c["adaptive_neuron_faster"], 0);
  EXPECT_EQ(c["wilcoxon_n"], 1);
  EXPECT_DOUBLE_EQ(c["sign_test_p"].get<double>(), 1.0);
}

}  // namespace
}  // namespace sarnwalk::experiment
