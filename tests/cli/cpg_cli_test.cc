#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_test_util.h"

namespace sarnwalk {
namespace {

using testing::RunCli;

TEST(CpgCli, WritesTheTimeSeriesColumns) {
  auto r = RunCli("cpg --gait tripod --steps 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string header = r.out.substr(0, r.out.find('\n'));
  EXPECT_EQ(header,
            "step,time_s,cpg_o1,cpg_o2,pcpg_1,pcpg_2,TR0,TR1,TR2,TL0,TL1,TL2,CR0,CR1,CR2,CL0,CL1,"
            "CL2,FR0,FR1,FR2,FL0,FL1,FL2,BJ");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 6);
  EXPECT_EQ(r.out.substr(header.size() + 1, 9), "1,0.0372,");
}

TEST(CpgCli, JsonAndOutFile) {
  const auto path = std::filesystem::temp_directory_path() / "sarnwalk_cpg_cli.json";
  std::filesystem::remove(path);
  auto r = RunCli("cpg --mi 0.09 --steps 3 --format json --direction backward --out " +
                  path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string json = testing::Slurp(path);
  EXPECT_EQ(json.rfind("{\"columns\":[\"step\",\"time_s\"", 0), 0u);
  std::filesystem::remove(path);
}

TEST(CpgCli, BadInputNamesTheValueAndExitsTwo) {
  auto r = RunCli("cpg --mi 0.9 --steps 10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mi must be in [0, 0.5], got 0.9"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");

  r = RunCli("cpg --gait gallop --steps 10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown gait 'gallop'; valid: wave"), std::string::npos) << r.err;

  r = RunCli("cpg --gait wave --steps -3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--steps: must be in [0, 1000000], got '-3'"), std::string::npos) << r.err;

  r = RunCli("cpg --gait wave --mi 0.1 --steps 3");
  EXPECT_EQ(r.exit_code, 2);

  r = RunCli("cpg --gait wave --steps 3 --direction up");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("locomotion.direction must be one of: forward, backward, left, right"),
            std::string::npos)
      << r.err;

  r = RunCli("cpg --gait wave --steps 3 --set locomotion.mii=3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown parameter 'locomotion.mii'"), std::string::npos) << r.err;
}

TEST(CpgCli, NoHalfWrittenOutputOnError) {
  const auto path = std::filesystem::temp_directory_path() / "sarnwalk_cpg_never.csv";
  std::filesystem::remove(path);
  auto r = RunCli("cpg --mi 0.7 --steps 3 --out " + path.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Cli, UnknownSubcommandAndOptionListTheValidOnes) {
  auto r = RunCli("bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown subcommand 'bogus'; valid subcommands: "), std::string::npos);
  EXPECT_NE(r.err.find("cpg"), std::string::npos);
  r = RunCli("cpg --gait wave --steps 3 --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("valid options of 'cpg': --help, --gait, --mi, --steps"), std::string::npos)
      << r.err;
  r = RunCli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("sarnwalk ", 0), 0u);
  r = RunCli("cpg --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--format TEXT:{csv,json}=csv"), std::string::npos);
}

}  // namespace
}  // namespace sarnwalk
