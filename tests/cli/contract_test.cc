// The command line's contract for bad input, as a table: each case exits 2, says what was wrong
// (and starts nothing before it), prints nothing on standard output, and writes nothing, neither
// in the working folder nor in the model cache (both fresh and empty for each case, and compared
// after).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_test_util.h"

namespace sarnwalk {
namespace {

struct BadInput {
  std::string args;      // after `sarnwalk`, run in an empty working folder
  std::string fragment;  // a part of the message on standard error
};

const std::vector<BadInput>& Cases() {
  static const std::vector<BadInput> cases = {
      {"bogus", "unknown subcommand 'bogus'; valid subcommands: cpg,"},
      {"run flat --bogus", "valid options of 'run':"},
      {"run nowhere", "unknown course 'nowhere'; valid: flat, gap"},
      {"run flat --gait hopping", "unknown gait 'hopping'; valid: wave"},
      {"run flat --controller walker", "unknown controller 'walker'; valid: open-loop, adaptive"},
      {"run flat --duration 0", "duration must be in (0, 3600] s, got 0"},
      {"run flat --duration nan", "duration must be in (0, 3600] s, got nan"},
      {"run flat --set nosuch.key=1", "unknown parameter 'nosuch.key'; valid: course,"},
      {"run flat --seed -1", "--seed: must be in [0, "},
      {"run flat --config .", "config file '.' is not a regular file"},
      {"run flat --config missing.toml", "cannot read config file 'missing.toml'"},
      {"run flat --controller adaptive --param friction=99", "friction must be in [0.05, 5]"},
      {"run flat --controller adaptive --model missing.txt", "cannot read file 'missing.txt'"},
      {"run mixed --controller autonomous --set terrain.step_on=2",
       "terrain.step_on must be in [0, 1], got 2"},
      {"run mixed --controller autonomous --set autonomous.gap_gait=tripod",
       "autonomous.gap_gait must be one of: wave, tetrapod, caterpillar"},
      {"run gap --controller adaptive --gait tripod",
       "the forward models are trained for wave, tetrapod, caterpillar, got gait 'tripod'"},
      {"run flat --set sim.control_period=1 --set sim.substeps=1", "use substeps >= 100"},
      {"run rough --param size=20 --param cell=0.02 --param plateau=0.05",
       "vertex-plateau comparisons, more than 1000000000"},
      {"cpg --gait wave --steps 0x10", "--steps: expects a decimal integer in [0, 1000000]"},
      {"cpg --gait wave --steps 100000000", "--steps: must be in [0, 1000000]"},
      {"train --out out --set sarn.sarn.reservoir.units=0",
       "sarn.sarn.reservoir.units must be in [1, 100000], got 0"},
      {"train --out out --set gait_block=1000000 --set cycles=100", "ticks is longer than the"},
      {"train --forward-model lstm", "--forward-model"},
      {"reservoir-bench --task narma10 --units 0", "--units must be >= 1, got 0"},
      {"train --out /proc/version/out", "cannot create the output folder '/proc/version/out'"},
      {"run flat --out /proc/version/out", "cannot create the output folder '/proc/version/out'"},
      {"experiment behaviours --out /proc/version/out", "cannot create the output folder"},
      {"experiment jumping", "unknown experiment 'jumping'; valid: behaviours, elastic-terrain"},
      {"experiment behaviours --out out --trials 0", "trials must be in [1, 999], got 0"},
      {"experiment behaviours --out out --trials 1000", "trials must be in [1, 999], got 1000"},
      {"experiment behaviours --out out --trials 1e3", "--trials: expects a decimal integer"},
      {"experiment behaviours --out out --set seed=3", "seed"},
      {"experiment elastic-terrain --out out --param elasticity=2", "elasticity"},
      {"experiment generalization --out out --family stairs", "unknown family 'stairs'; valid: "},
      {"experiment behaviours --out out --family two-gap",
       "--family is not an option of behaviours"},
      {"experiment behaviours --out out --model missing.txt", "cannot read file 'missing.txt'"},
  };
  return cases;
}

TEST(CliContract, BadInputExitsTwoSaysWhatAndWritesNothing) {
  const auto base = std::filesystem::temp_directory_path() /
                    ("sarnwalk_contract_" + std::to_string(::getpid()));
  for (const BadInput& c : Cases()) {
    std::filesystem::remove_all(base);
    const auto work = base / "work", cache = base / "cache";
    std::filesystem::create_directories(work);
    std::filesystem::create_directories(cache);
    const auto r = testing::RunCli(
        c.args, "cd " + work.string() + " && XDG_CACHE_HOME=" + cache.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << c.args;
    // the check comes first: no progress line ("running experiment ...") before the error
    EXPECT_EQ(r.err.find("running "), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(work)) << c.args << ": wrote in the working folder";
    EXPECT_TRUE(std::filesystem::is_empty(cache)) << c.args << ": wrote in the model cache";
  }
  std::filesystem::remove_all(base);
}

}  // namespace
}  // namespace sarnwalk
