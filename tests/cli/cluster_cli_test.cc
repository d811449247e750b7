// `experiment --shard`, the Slurm job-array variables and `experiment --aggregate`
// (docs/cluster.md)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace sarnwalk {
namespace {

using testing::RunCli;
using testing::Slurp;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_cluster_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ClusterCli, ABadShardIsRefusedAndNothingIsWritten) {
  const auto dir = TempDir("bad");
  for (const char* bad : {"4/4", "1/0", "a/b", "2"}) {
    const auto r = RunCli("experiment behaviours --trials 1 --shard " + std::string(bad) +
                          " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
  auto r = RunCli("experiment behaviours --trials 1 --out " + dir.string(),
                  "SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("SLURM_ARRAY_TASK_ID=3"), std::string::npos) << r.err;
  r = RunCli("experiment behaviours --shard 0/2 --aggregate --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// a tiny `experiment sweep` (no forward models, so nothing is trained) of `duration` s per trial
std::string Sweep(const std::string& duration = "0.1") {
  return "experiment sweep --course flat --grid forward_model=none --grid course.friction=1,2 "
         "--trials 1 --no-plot --jobs 1 --duration " +
         duration + " ";
}

TEST(ClusterCli, ShardsWriteRecordsAndTheAggregationTheTablesOfASingleRun) {
  const auto dir = TempDir("shards");
  auto r = RunCli(Sweep() + "--shard 0/2 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "trials.csv"));  // a shard writes no table
  EXPECT_TRUE(std::filesystem::exists(dir / "records" /
                                      "flat_forward_model=none_course.friction=1_1.json"));
  // progress in a log: plain lines, no carriage return
  EXPECT_NE(r.err.find("experiment sweep shard 0/2: 1/1 trials (100%), 0 s elapsed\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  // the other shard missing: listed, exit 4, no tables
  r = RunCli(Sweep() + "--aggregate --out " + dir.string());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("1 trials have no record"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("  flat_forward_model=none_course.friction=2_1\n"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "trials.csv"));
  // shard 1 of 2 as the second task of a job array --array=0-1
  r = RunCli(Sweep() + "--out " + dir.string(),
             "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=1 "
             "SLURM_ARRAY_TASK_COUNT=2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("shard 1/2: 1 trials done (0 reused)"), std::string::npos) << r.err;
  r = RunCli(Sweep() + "--aggregate --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli(Sweep() + "--out " + (dir / "single").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* table : {"trials.csv", "conditions.json"}) {
    EXPECT_EQ(Slurp(dir / table), Slurp(dir / "single" / table)) << table;
  }
  // records of another duration are refused
  r = RunCli(Sweep("0.2") + "--aggregate --out " + dir.string());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("2 records were made with other parameters"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sarnwalk
