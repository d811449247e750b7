// The result's field list (trial_result.h): JSON both ways, the table columns and cells, the
// failure text.
#include "sarnwalk/experiment/trial_result.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sarnwalk::experiment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(TrialResult, JsonHasEveryFieldWithNaNAsNull) {
  TrialResult r;
  r.traverse_time_s = kNaN;
  r.distance_m = 1.25;
  r.ticks = 7;
  r.series.columns = {"time_s"};  // not a field
  const nlohmann::json j = ResultJson(r);
  EXPECT_EQ(j.size(), 22u);
  EXPECT_TRUE(j["traverse_time_s"].is_null());
  EXPECT_EQ(j["distance_m"], 1.25);
  EXPECT_EQ(j["ticks"], 7);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["fell"], false);
  EXPECT_FALSE(j.contains("series"));
}

TEST(TrialResult, ReadsBackWhatItWrote) {
  TrialResult r;
  r.status = "unstable";
  r.reason = "velocity blow-up";
  r.success = true;
  r.traverse_time_s = 12.5;
  r.fall_time_s = kNaN;
  r.warnings = 2;
  r.ticks = 300;
  const TrialResult back = ResultFromJson(ResultJson(r));
  EXPECT_EQ(ResultJson(back), ResultJson(r));
  EXPECT_TRUE(std::isnan(back.fall_time_s));
  // a record of a trial that threw: missing numbers read as NaN, not 0
  const TrialResult error =
      ResultFromJson({{"status", "error"}, {"reason", "bad"}, {"success", false}});
  EXPECT_EQ(error.status, "error");
  EXPECT_TRUE(std::isnan(error.distance_m));
  EXPECT_FALSE(error.fell);
  EXPECT_EQ(ResultFromJson(nlohmann::json::object()).status, "error");
  EXPECT_TRUE(std::isnan(ResultFromJson({{"distance_m", "far"}}).distance_m));
}

TEST(TrialResult, TableColumnsAndCells) {
  EXPECT_EQ(ResultTableColumns(),
            (std::vector<std::string>{"status", "success", "traverse_time_s", "distance_m", "fell",
                                      "reason", "end_section"}));
  TrialResult r;
  r.traverse_time_s = kNaN;
  r.distance_m = 0.7271396353;
  r.fell = true;
  r.reason = "fell: body tilt beyond 60 deg";
  r.end_section = "gap";
  EXPECT_EQ(ResultTableCells(r),
            (std::vector<std::string>{"ok", "0", "", "0.7271396353", "1",
                                      "fell: body tilt beyond 60 deg", "gap"}));
}

TEST(TrialResult, FailureTextGivesTheReasonOrTheTimeOut) {
  TrialResult r;
  r.sim_time_s = 300.018;
  EXPECT_EQ(FailureText(r), "timeout: goal not reached in 300.018 s");
  r.reason = "fell: body tilt beyond 60 deg";
  EXPECT_EQ(FailureText(r), "fell: body tilt beyond 60 deg");
  r.success = true;
  r.reason = "";
  EXPECT_EQ(FailureText(r), "");
}

}  // namespace
}  // namespace sarnwalk::experiment
