// Runs the real `sarnwalk reservoir-bench` binary.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_test_util.h"

namespace {

using sarnwalk::testing::CliResult;

// stdout and stderr together.
struct BinaryRun {
  int exit_code = -1;
  std::string output;
};

BinaryRun RunBinary(const std::string& args) {
  const CliResult r = sarnwalk::testing::RunCli(args);
  return {r.exit_code, r.out + r.err};
}

TEST(ReservoirBenchCliTest, JsonFieldsForNarma) {
  const BinaryRun run = RunBinary("reservoir-bench --task narma10 --units 20 --seed 3 --format json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j.at("task"), "narma10");
  EXPECT_EQ(j.at("units"), 20);
  EXPECT_EQ(j.at("seed"), 3);
  EXPECT_GT(j.at("nrmse").get<double>(), 0.0);
  EXPECT_LT(j.at("nrmse").get<double>(), 1.0);
  EXPECT_GT(j.at("us_per_step").get<double>(), 0.0);
  EXPECT_FALSE(j.contains("memory_capacity"));
}

TEST(ReservoirBenchCliTest, JsonFieldsForMemoryCapacity) {
  const BinaryRun run = RunBinary(
      "reservoir-bench --task memory-capacity --units 10 --readout ridge --format json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j.at("task"), "memory-capacity");
  const double mc = j.at("memory_capacity").get<double>();
  EXPECT_GT(mc, 1.0);
  EXPECT_LE(mc, 10.0);
  EXPECT_FALSE(j.contains("nrmse"));
}

TEST(ReservoirBenchCliTest, TextSaysWhatNrmseIs) {
  const BinaryRun run = RunBinary("reservoir-bench --units 10 --adapt ip");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("NRMSE = RMSE / std of the target"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("us_per_step"), std::string::npos);
}

TEST(ReservoirBenchCliTest, BadInputExitsTwoWithMessage) {
  BinaryRun run = RunBinary("reservoir-bench --units 0");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--units must be >= 1, got 0"), std::string::npos) << run.output;
  run = RunBinary("reservoir-bench --units -5");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  run = RunBinary("reservoir-bench --set reservoir.connectivity=1.5");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("connectivity must be in (0, 1], got 1.5"), std::string::npos)
      << run.output;
  run = RunBinary("reservoir-bench --set reservoir.connectivity=0");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  run = RunBinary("reservoir-bench --task xor");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("narma10"), std::string::npos) << run.output;
  run = RunBinary("reservoir-bench --readout lms");
  EXPECT_EQ(run.exit_code, 2) << run.output;
}

}  // namespace
