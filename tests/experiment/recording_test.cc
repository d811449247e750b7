// Live plots of a trial's series columns (recording.h): the trial gives every tick's row to
// TrialHooks::on_row without keeping the series, the row is the recorded one, and a bad plot signal
// is refused at construction, naming it and listing the columns.
#include "sarnwalk/experiment/recording.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/trial.h"
#include "support/robot.h"

namespace sarnwalk::experiment {
namespace {

TEST(Recording, OnRowSeesTheRecordedRowsWithoutKeepingThem) {
  TrialParams p = TrialDefaultsFor("flat");
  p.duration = 0.3;
  p.record_series = true;
  const TrialResult recorded = RunTrial(p, testing::RobotXml());
  p.record_series = false;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> columns;
  TrialHooks hooks;
  hooks.on_row = [&](const std::vector<std::string>& c, const std::vector<double>& row) {
    columns = c;
    rows.push_back(row);
  };
  const TrialResult seen = RunTrial(p, testing::RobotXml(), hooks);
  EXPECT_TRUE(seen.series.rows.empty());
  EXPECT_EQ(columns, recorded.series.columns);
  EXPECT_EQ(rows, recorded.series.rows);  // bit for bit
  EXPECT_EQ(columns, SeriesColumns(ResolveTrial(p)));
  EXPECT_EQ(seen.distance_m, recorded.distance_m);
}

TEST(Recording, ABadPlotSignalIsNamedWithTheValidColumns) {
  const ResolvedTrial trial = ResolveTrial(TrialDefaultsFor("flat"));
  RecordingParams rec;
  rec.video = "unused.mp4";
  rec.plot_signals = {"cmd_TR0+no_such_signal"};
  try {
    TrialRecorder recorder(rec, trial);
    FAIL() << "no error";
  } catch (const UserError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'no_such_signal'"), std::string::npos) << what;
    EXPECT_NE(what.find("time_s, x, y, z"), std::string::npos) << what;
  }
  rec.plot_signals = {"cmd_TR0"};
  rec.plot_window = 0.0;
  EXPECT_THROW((TrialRecorder{rec, trial}), UserError);
  rec.plot_window = 10.0;
  rec.plot_signals = {"x", "y", "z", "roll", "pitch"};  // one panel too many
  EXPECT_THROW((TrialRecorder{rec, trial}), UserError);
}

}  // namespace
}  // namespace sarnwalk::experiment
