// The recorded time series (trial.h SeriesDictionary): one dictionary entry per column, the
// controller's signals are what it computed (a replay of the recorded sensors gives the same
// reflex state and commands), and recording changes no result.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "sarnwalk/control/adaptive_controller.h"
#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/trial.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

using testing::RobotXml;

TrialParams Params(const std::string& controller, const std::string& forward_model,
                   double duration) {
  TrialParams p = TrialDefaultsFor("gap");
  p.controller = controller;
  p.forward_model = forward_model;
  p.duration = duration;
  p.record_series = true;
  return p;
}

// the column index of every name.
std::map<std::string, size_t> Index(const io::Table& t) {
  std::map<std::string, size_t> m;
  for (size_t i = 0; i < t.columns.size(); ++i) m[t.columns[i]] = i;
  return m;
}

TEST(Series, DictionaryCoversEveryColumnAndOnlyThose) {
  for (const char* controller : {"open-loop", "adaptive"}) {
    const TrialResult r = RunTrial(Params(controller, "none", 0.5), RobotXml());
    ASSERT_EQ(r.series.columns.size(), r.series_dictionary.size()) << controller;
    std::set<std::string> names;
    for (size_t i = 0; i < r.series.columns.size(); ++i) {
      EXPECT_EQ(r.series_dictionary[i].name, r.series.columns[i]);
      EXPECT_FALSE(r.series_dictionary[i].meaning.empty()) << r.series.columns[i];
      names.insert(r.series.columns[i]);
    }
    EXPECT_EQ(names.size(), r.series.columns.size()) << controller << ": a name twice";
    for (const auto& row : r.series.rows) ASSERT_EQ(row.size(), r.series.columns.size());
    // the network's signals in both, the reflexes' only in the adaptive controller
    EXPECT_TRUE(names.count("cpg_o1") && names.count("ctr_premotor_L2") && names.count("cmd_BJ"));
    EXPECT_EQ(names.count("delta_R0"), std::string(controller) == "adaptive" ? 1u : 0u);
  }
}

TEST(Series, DictionaryCsvQuotesTextWithCommas) {
  const std::vector<control::SignalInfo> d = {{"a", "m", "one, two", "S"},
                                              {"b", "", "say \"x\"", ""}};
  EXPECT_EQ(DictionaryCsv(d),
            "name,unit,meaning,symbol\na,m,\"one, two\",S\nb,,\"say \"\"x\"\"\",\n");
}

// the sensors of row `t` as the controller read them in tick t + 1.
SensorFrame FrameOf(const io::Table& t, const std::map<std::string, size_t>& col, size_t row) {
  const auto& v = t.rows[row];
  auto at = [&](const std::string& name) { return v[col.at(name)]; };
  SensorFrame f;
  f.time = at("time_s");
  for (int m = 0; m < kNumMotors; ++m)
    f.joint_angle[m] = at("angle_" + std::string(kMotorNames[m]));
  for (int i = 0; i < kNumLegs; ++i) {
    f.foot_contact[i] = at("contact_" + std::string(kLegNames[i]));
    f.leg_ir[i] = at("ir_" + std::string(kLegNames[i]));
  }
  f.front_range = {at("range_FR"), at("range_FL")};
  f.trunk_contact = {at("trunk_contact_rear"), at("trunk_contact_front")};
  f.body_rpy = {at("roll"), at("pitch"), at("yaw")};
  f.body_position = {at("x"), at("y"), at("z")};
  return f;
}

// an adaptive run with the SARN models on the gap course, through the start of a crossing
// (seed 1 reaches the gap at ~7 s): Delta = RF - FC, with FC the previous row's contact and RF the
// previous row's prediction; a replay of the recorded sensors gives the recorded S, E, G, k and
// commands; cmd_BJ is the backbone command; the result is the same without recording.
TEST(Series, AdaptiveGapRunRecordsWhatTheControllerComputed) {
  TrialParams p = Params("adaptive", "sarn", 10.0);
  p.models = LoadOrTrainModels("sarn", "", RobotXml());
  const ResolvedTrial trial = ResolveTrial(p);
  const TrialResult r = RunTrial(trial, RobotXml());
  ASSERT_EQ(r.status, "ok") << r.reason;
  const io::Table& s = r.series;
  const auto col = Index(s);
  control::AdaptiveController replay(trial.controller);
  double max_search = 0;
  int crossing_ticks = 0;
  for (size_t t = 1; t < s.rows.size(); ++t) {
    const auto& v = s.rows[t];
    const MotorCommand& cmd = replay.Step(FrameOf(s, col, t - 1));
    for (int m = 0; m < kNumMotors; ++m) {
      ASSERT_EQ(v[col.at("cmd_" + std::string(kMotorNames[m]))], cmd[m]) << "tick " << t;
    }
    for (int i = 0; i < kNumLegs; ++i) {
      const std::string leg(kLegNames[i]);
      const double rf = v[col.at("rf_" + leg)], fc = v[col.at("fc_" + leg)];
      ASSERT_EQ(v[col.at("delta_" + leg)], rf - fc) << "tick " << t << " leg " << leg;
      if (t > 1) {
        ASSERT_EQ(fc, s.rows[t - 1][col.at("contact_" + leg)]) << "tick " << t;
        ASSERT_EQ(rf, s.rows[t - 1][col.at("prediction_" + leg)]) << "tick " << t;
      }
      const control::LegReflexState& st = replay.reflex_state().legs[i];
      ASSERT_EQ(v[col.at("search_" + leg)], st.search) << "tick " << t << " leg " << leg;
      ASSERT_EQ(v[col.at("elevate_" + leg)], st.elevate) << "tick " << t << " leg " << leg;
      ASSERT_EQ(v[col.at("search_peak_prev_" + leg)], st.search_peak_prev);
      ASSERT_EQ(v[col.at("ctr_premotor_" + leg)], replay.network().ctr_premotor(Leg(i)));
      max_search = std::max(max_search, st.search);
    }
    ASSERT_EQ(v[col.at("gap_signal")], replay.reflex_state().gap.signal) << "tick " << t;
    ASSERT_EQ(v[col.at("gap_counter")], replay.reflex_state().gap.counter) << "tick " << t;
    ASSERT_EQ(v[col.at("cmd_BJ")], std::clamp(v[col.at("backbone_cmd")], -1.0, 1.0));
    crossing_ticks += v[col.at("gap_counter")] > 0;
  }
  EXPECT_GT(max_search, 1.0);     // the errors drove the searching accumulator
  EXPECT_GT(crossing_ticks, 10);  // and a gap crossing started

  TrialParams quiet = trial.params;
  quiet.record_series = false;
  const TrialResult q = RunTrial(quiet, RobotXml());
  EXPECT_TRUE(q.series.rows.empty());
  nlohmann::json a = ResultJson(r), b = ResultJson(q);
  for (const char* wall : {"wall_time_s", "realtime_factor"}) a.erase(wall), b.erase(wall);
  EXPECT_EQ(a.dump(), b.dump());
}

// the rule in use adds its own state: the dasgupta2015 rule's low-passed foot signal f, prediction
// p and error ebar, recomputed here from the recorded FC and RF columns with the rule's equations
// (f(t) = a (1 - 2 FC) + (1 - a) f(t-1), p likewise from RF, ebar(t) = l ebar(t-1) + (1 - l)(f -
// p)).
TEST(Series, TheRuleInUseRecordsItsOwnState) {
  TrialParams p = Params("adaptive", "sarn", 5.0);
  p.models = LoadOrTrainModels("sarn", "", RobotXml());
  p.reflex.rule = "dasgupta2015";
  const TrialResult r = RunTrial(p, RobotXml());
  ASSERT_EQ(r.status, "ok") << r.reason;
  const auto col = Index(r.series);
  ASSERT_TRUE(col.count("rule_error_lp_R0") && col.count("rule_search_prev_L2"));
  EXPECT_EQ(col.count("rule_elevate_prev_R0"), 0u);  // the dead-band rule's column is not there
  const double a = p.reflex.manoonpong2013.an_foot_filter,
               l = p.reflex.dasgupta2015.rc_error_lowpass;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string name(kLegNames[leg]);
    double f = -1, pr = -1, ebar = 0;
    // rows 0 (the start) and 1 (the first tick) come before the first reflex step
    for (size_t t = 2; t < r.series.rows.size(); ++t) {
      const auto& v = r.series.rows[t];
      f = a * (1 - 2 * v[col.at("fc_" + name)]) + (1 - a) * f;
      pr = a * (1 - 2 * v[col.at("rf_" + name)]) + (1 - a) * pr;
      ebar = l * ebar + (1 - l) * (f - pr);
      ASSERT_NEAR(v[col.at("rule_foot_signal_" + name)], f, 1e-12) << name << " row " << t;
      ASSERT_NEAR(v[col.at("rule_predicted_signal_" + name)], pr, 1e-12) << name << " row " << t;
      ASSERT_NEAR(v[col.at("rule_error_lp_" + name)], ebar, 1e-12) << name << " row " << t;
    }
  }
}

}  // namespace
}  // namespace sarnwalk::experiment
