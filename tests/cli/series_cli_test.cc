// `run --out DIR`: series.csv and its dictionary columns.csv load in pandas with one call each,
// and every column has its dictionary entry (tools/load_series.py with the build's Python).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace sarnwalk::testing {
namespace {

TEST(SeriesCli, PandasLoadsTheSeriesAndEveryColumnHasAnEntry) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_series_cli_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const CliResult run = RunCli(
      "run gap --controller adaptive --forward-model none --duration 1 "
      "--out " +
      dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(std::filesystem::exists(dir / "columns.csv")) << run.err;
  const std::string cmd = std::string(SARNWALK_PYTHON) + " " + SARNWALK_SOURCE_DIR +
                          "/tools/load_series.py " + dir.string() + " > " +
                          (dir / "py.out").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string out = Slurp(dir / "py.out");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  EXPECT_NE(out.find("dictionary ok"), std::string::npos) << out;
  EXPECT_NE(out.find(" rows"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sarnwalk::testing
