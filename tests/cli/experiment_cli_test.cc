#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_test_util.h"

namespace sarnwalk {
namespace {

using testing::RunCli;

TEST(ExperimentCli, BadInputNamesTheValidValuesAndExitsTwo) {
  auto r = RunCli("experiment jumping");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find("unknown experiment 'jumping'; valid: behaviours, elastic-terrain, gap-width, generalization, sweep"),
      std::string::npos)
      << r.err;
  r = RunCli("experiment behaviours --trials 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("trials must be in [1, 999], got 0"), std::string::npos) << r.err;
  r = RunCli("experiment behaviours --format yaml");
  EXPECT_EQ(r.exit_code, 2);
}

// the output folder reaches the plot script as one argument, through no shell: quotes and ';' in it
// run nothing.
TEST(ExperimentCli, AnOutputFolderWithQuotesRunsNoCommand) {
  const auto base = std::filesystem::temp_directory_path() /
                    ("sarnwalk_experiment_quote_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  const auto marker = base / "injected";
  const std::string out = (base / "q").string() + "'; touch " + marker.string() + "; echo '";
  const auto r = RunCli("experiment behaviours --trials 1 --duration 0.1 --jobs 2 --out \"" + out +
                        "\"");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / "trials.csv")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(marker));
  std::filesystem::remove_all(base);
}

// an experiment in which a trial became unstable exits 3 and lists the trials; the tables are
// written all the same.
TEST(ExperimentCli, UnstableTrialsMakeANonZeroExitAndAreListed) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_experiment_unstable_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto r = RunCli("experiment behaviours --trials 1 --duration 0.2 --no-plot --out " +
                        dir.string() + " --set sim.max_velocity=1");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("14 of 14 trials did not run to their end"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("flat_sarn_1: unstable: velocity blow-up"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "trials.csv"));
  std::filesystem::remove_all(dir);
}

// a short gap-width run: the tables, the falls and time-outs per condition and the summary
TEST(ExperimentCli, GapWidthWritesItsSummary) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_experiment_gap_width_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto r =
      RunCli("experiment gap-width --trials 1 --duration 0.2 --no-plot --format json --out " +
             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["conditions"].size(), 33u);
  EXPECT_EQ(j["conditions"][0]["timeouts"], 1);  // 0.2 s: no trial reaches the goal or falls
  EXPECT_EQ(j["conditions"][0]["falls"], 0);
  ASSERT_EQ(j["summary"]["forward_models"].size(), 3u);
  EXPECT_TRUE(j["summary"]["forward_models"][1]["widest_width_m"].is_null());
  EXPECT_TRUE(std::filesystem::exists(dir / "trials.csv"));
  std::filesystem::remove_all(dir);
}

// --model gives the forward models of a kind instead of the cached default ones (nothing trained)
TEST(ExperimentCli, ModelFilesReplaceTheCachedDefaults) {
  const std::string corpus = std::string(SARNWALK_SOURCE_DIR) + "/fuzz/corpus/model_file/";
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_experiment_model_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  auto r = RunCli("experiment elastic-terrain --trials 1 --duration 0.2 --no-plot --out " +
                  dir.string() + " --model " + corpus + "sarn_units3.json --model " + corpus +
                  "adaptive_neuron.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("using sarn forward models " + corpus + "sarn_units3.json"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("cached"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("training"), std::string::npos) << r.err;
  r = RunCli("experiment behaviours --model " + corpus + "truncated.json --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("truncated.json: not a JSON document"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

// an output folder that cannot be written is refused before any model is loaded or trial run
// (with two jobs it used to end in SIGABRT after the first trials).
TEST(ExperimentCli, AnUnwritableOutputFolderIsRefusedFirst) {
  const auto base = std::filesystem::temp_directory_path() /
                    ("sarnwalk_experiment_unwritable_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  { std::ofstream(base / "a_file") << "x"; }
  const auto r = RunCli("experiment behaviours --trials 1 --duration 0.1 --jobs 2 --out " +
                        (base / "a_file" / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot create the output folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("cached"), std::string::npos) << r.err;  // no model was loaded
  std::filesystem::remove_all(base);
}

// runs `sarnwalk experiment <args> --out <dir>`, which must exit 2 with `message` in its errors.
testing::CliResult ExpectRefused(const std::string& args, const std::filesystem::path& dir,
                                 const std::string& message) {
  auto r = RunCli("experiment " + args + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  return r;
}

// --set changes a trial parameter of every trial; the keys that define the conditions are refused,
// and a bad key or value fails before anything is written.
TEST(ExperimentCli, SetOverridesTrialParametersButNotTheConditions) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_experiment_set_never";
  std::filesystem::remove_all(dir);
  ExpectRefused("elastic-terrain --set seed=3", dir, "'seed' cannot be set in an experiment");
  ExpectRefused("behaviours --set forward_model=none", dir, "'forward_model' cannot be set");
  ExpectRefused(
      "elastic-terrain --set reflex.rule=pid", dir,
      "reflex.rule must be one of: auto, dead-band, manoonpong2013, dasgupta2015, got pid");
  ExpectRefused("elastic-terrain --set reflex.rule=dead-band", dir,
                "reflex rule 'dead-band' cannot be set in elastic-terrain");
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// --param sets a course parameter of every trial, but not one that defines a condition; every
// value is checked before any model is loaded and before anything is written.
TEST(ExperimentCli, ParamSetsACourseParameterButNotOneThatDefinesAConditionAndChecksItFirst) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_experiment_param_never";
  std::filesystem::remove_all(dir);
  ExpectRefused("elastic-terrain --param elasticity=3", dir,
                "course parameter 'elasticity' cannot be set in this experiment: it defines a "
                "condition (elasticity=1)");
  ExpectRefused("behaviours --param width=0.2", dir, "'width' cannot be set in this experiment");
  const auto r = ExpectRefused("elastic-terrain --param friction=99", dir,
                               "friction must be in [0.05, 5], got 99");
  EXPECT_EQ(r.err.find("using cached"), std::string::npos) << "checked before loading models";
  ExpectRefused("elastic-terrain --param friction", dir,
                "course parameter 'friction' must be name=value");
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// train: the forward model of a config file is used unless --forward-model is given; --set last.
TEST(TrainCli, TheConfigFileIsUsedAndTheOptionGivenBeatsIt) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_train_cli_config";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "c.toml") << "forward_model = \"adaptive-neuron\"\n"; }
  const std::string config = " --show-config --config " + (dir / "c.toml").string();
  const std::string an = "forward_model = \"adaptive-neuron\"", sarn = "forward_model = \"sarn\"";
  EXPECT_NE(RunCli("train" + config).out.find(an), std::string::npos);
  EXPECT_NE(RunCli("train --forward-model sarn" + config).out.find(sarn), std::string::npos);
  EXPECT_NE(RunCli("train --forward-model sarn --set forward_model=adaptive-neuron" + config)
                .out.find(an),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(TrainCli, BadInputNamesTheRangeAndWritesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_train_cli_never";
  std::filesystem::remove_all(dir);
  auto r = RunCli("train --out " + dir.string() + " --set sarn.sarn.reservoir.units=0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sarn.sarn.reservoir.units must be in [1, 100000], got 0"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir));
  r = RunCli("train --forward-model lstm");
  EXPECT_EQ(r.exit_code, 2);
  // a walk too long to keep in memory is refused before it starts (it ended in bad_alloc)
  r = RunCli("train --out " + dir.string() + " --set gait_block=1000000 --set cycles=100");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("= 300000000 ticks is longer than the 1000000 ticks"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(RunCli, AdaptiveControllerRejectsACorruptModelFile) {
  const auto path = std::filesystem::temp_directory_path() / "sarnwalk_corrupt.json";
  {
    std::ofstream out(path);
    out << "{\"checksum\": \"fnv1a64:0000000000000000\", \"format\": \"sarnwalk-forward-models\", "
           "\"kind\": \"sarn\", \"legs\": {}, \"version\": 2}\n";
  }
  auto r = RunCli("run gap --controller adaptive --model " + path.string() + " --duration 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("checksum mismatch: the file is corrupt"), std::string::npos) << r.err;
  {
    std::ofstream out(path);
    out << "sarnwalk-forward-models 1\nkind sarn\nleg R0 3\nabc\nchecksum 0000000000000000\n";
  }
  r = RunCli("run gap --controller adaptive --model " + path.string() + " --duration 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("convert them with: sarnwalk convert-model " + path.string() + " NEW.json"),
            std::string::npos)
      << r.err;
  r = RunCli("run gap --controller adaptive --model /nonexistent/m.txt --duration 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot read file '/nonexistent/m.txt'"), std::string::npos) << r.err;
  std::filesystem::remove(path);
}

TEST(RunCli, ControlConditionNeedsNoModels) {
  auto r = RunCli("run flat --controller adaptive --forward-model none --duration 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"forward_model\": \"none\""), std::string::npos) << r.out;
}

}  // namespace
}  // namespace sarnwalk

namespace sarnwalk {
namespace {

// --show-config prints every parameter as TOML; that text loads back through --config unchanged.
TEST(ShowConfig, PrintsLoadableTomlForTrainAndRun) {
  for (const std::string cmd : {"train", "run gap"}) {
    auto r = testing::RunCli(cmd + " --show-config --set sim.substeps=6");
    ASSERT_EQ(r.exit_code, 0) << cmd << ": " << r.err;
    EXPECT_NE(r.out.find("substeps = 6"), std::string::npos) << r.out;
    const auto path = std::filesystem::temp_directory_path() / "sarnwalk_show_config.toml";
    {
      std::ofstream out(path);
      out << r.out;
    }
    auto again = testing::RunCli(cmd + " --show-config --config " + path.string());
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(again.out, r.out) << cmd;
    std::filesystem::remove(path);
  }
}

}  // namespace
}  // namespace sarnwalk
