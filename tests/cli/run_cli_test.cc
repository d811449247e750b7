// `sarnwalk run` and `sarnwalk courses`, through the real binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_test_util.h"
#include "sarnwalk/sim/mujoco_version.h"
#include "sarnwalk/version.h"

namespace sarnwalk {
namespace {

using testing::RunCli;

TEST(CoursesCli, ListsEveryCourseWithParametersUnitsDefaultsAndRanges) {
  auto r = RunCli("courses");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"flat:", "gap:", "rough:", "obstacle:", "stairs:", "mixed:"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
  EXPECT_NE(r.out.find("width       0.15 m        [0, 0.5] m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max_height  0.08 m"), std::string::npos);
  EXPECT_NE(r.out.find("elasticity"), std::string::npos);
  auto j = RunCli("courses --format json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto list = nlohmann::json::parse(j.out);
  ASSERT_EQ(list.size(), 6u);
  EXPECT_EQ(list[1]["name"], "gap");
  EXPECT_EQ(list[1]["params"][3]["name"], "width");
  EXPECT_EQ(list[1]["params"][3]["unit"], "m");
  EXPECT_DOUBLE_EQ(list[1]["params"][3]["default"].get<double>(), 0.15);
  // what a trial on each course takes unless told otherwise
  EXPECT_NE(r.out.find("  trial defaults: gait caterpillar, backbone gap, heading.gain=5\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("trial defaults: gait tetrapod, backbone none, reflex.search_ctr_gain=3"),
            std::string::npos);
  EXPECT_EQ(list[4]["trial_defaults"]["gait"], "wave");
  EXPECT_EQ(list[4]["trial_defaults"]["backbone"], "climb");
  EXPECT_EQ(list[2]["trial_defaults"]["sets"].size(), 4u);
  EXPECT_EQ(list[5]["name"], "mixed");
  EXPECT_NE(r.out.find("order           seeded"), std::string::npos) << r.out;
}

TEST(RunCli, PrintsTheJsonSummary) {
  auto r = RunCli("run flat --controller open-loop --gait tripod --duration 3 --param length=0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"success", "traverse_time_s", "distance_m", "fell", "mean_speed_m_s",
                          "warnings", "sim_time_s", "wall_time_s", "realtime_factor", "status"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["warnings"], 0);
  EXPECT_EQ(j["fell"], false);
  EXPECT_NEAR(j["sim_time_s"].get<double>(), 3.0, 0.04);
  EXPECT_DOUBLE_EQ(j["course_params"]["length"].get<double>(), 0.05);
  EXPECT_EQ(r.err, "");  // no progress output when stderr is not a terminal
}

TEST(RunCli, OutWritesSeriesAndSummary) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_run_cli_out";
  std::filesystem::remove_all(dir);
  auto r = RunCli("run rough --gait tetrapod --duration 1 --seed 4 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = testing::Slurp(dir / "series.csv");
  EXPECT_EQ(csv.rfind("time_s,x,y,z,roll,pitch,yaw,angle_TR0", 0), 0u);
  // the commands, the terrain truth and the trunk contacts, then the controller's signals (the
  // open-loop one: the network's)
  EXPECT_NE(csv.find("cmd_BJ,terrain_truth,trunk_contact_rear,trunk_contact_front,cpg_o1,"),
            std::string::npos);
  EXPECT_EQ(testing::Slurp(dir / "columns.csv").rfind("name,unit,meaning,symbol\ntime_s,s,", 0),
            0u);
  const auto summary = nlohmann::json::parse(testing::Slurp(dir / "summary.json"));
  EXPECT_EQ(summary["seed"], 4);
  EXPECT_EQ(nlohmann::json::parse(r.out), summary);
  // where it came from and with what: provenance, every trial parameter, and a params.toml that
  // runs the same trial again
  EXPECT_EQ(summary["provenance"]["mujoco"], sim::MujocoVersion());
  EXPECT_EQ(summary["provenance"]["sarnwalk"], kVersion);
  EXPECT_EQ(summary["trial_params"]["seed"], 4);
  EXPECT_EQ(summary["trial_params"]["gait"], "tetrapod");
  const auto again = RunCli("run rough --config " + (dir / "params.toml").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  auto a = nlohmann::json::parse(again.out), b = summary;
  for (auto* j : {&a, &b}) {
    j->erase("wall_time_s");
    j->erase("realtime_factor");
    (*j)["trial_params"].erase("record_series");  // set by --out
  }
  EXPECT_EQ(a, b);
  std::filesystem::remove_all(dir);
}

TEST(RunCli, BadInputListsTheValidNamesOrRangeAndExitsTwo) {
  auto r = RunCli("run swamp");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown course 'swamp'; valid: flat, gap, rough, obstacle, stairs"),
            std::string::npos)
      << r.err;
  r = RunCli("run gap --param wdth=0.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find("unknown parameter 'wdth'; valid: elasticity, friction, layer, width, width2"),
      std::string::npos)
      << r.err;
  r = RunCli("run gap --param width=0.9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("width must be in [0, 0.5] m, got 0.9"), std::string::npos) << r.err;
  r = RunCli("run flat --param elasticity=0.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("elasticity must be in [1, 100], got 0.5"), std::string::npos) << r.err;
  r = RunCli("run flat --gait gallop");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("tetrapod"), std::string::npos) << r.err;
  r = RunCli("run flat --controller magic");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("open-loop"), std::string::npos) << r.err;
  r = RunCli("run flat --duration -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("duration"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(RunCli, SnapshotsAtChosenTimes) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_run_cli_snaps";
  std::filesystem::remove_all(dir);
  auto r = RunCli("run flat --duration 1 --width 160 --height 120 --snapshots " + dir.string() +
                  " --snapshot-times 0,0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 2);
  std::filesystem::remove_all(dir);
}

// a parameter given by --set or --config is used, whatever the options' defaults; precedence:
// defaults < --config < the options given < --set. A --set before the course is not the course.
TEST(RunCli, SetAndConfigAreUsedAndComeAfterTheOptionsGiven) {
  const auto sim_time = [](const testing::CliResult& r) {
    return nlohmann::json::parse(r.out).value("sim_time_s", 0.0);
  };
  auto r = RunCli("run flat --set duration=2 --set gait=wave --set seed=7");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.value("sim_time_s", 0.0), 2.0, 0.04);  // it ran 20 s of tetrapod with seed 1
  EXPECT_EQ(j.value("gait", ""), "wave");
  EXPECT_EQ(j.value("seed", 0), 7);

  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_run_cli_config";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "c.toml") << "duration = 2.0\ngait = \"wave\"\nseed = 7\n"; }
  r = RunCli("run flat --config " + (dir / "c.toml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.value("sim_time_s", 0.0), 2.0, 0.04);
  EXPECT_EQ(j.value("gait", ""), "wave");
  EXPECT_EQ(j.value("seed", 0), 7);
  r = RunCli("run flat --config " + (dir / "c.toml").string() + " --duration 1");
  EXPECT_NEAR(sim_time(r), 1.0, 0.04) << r.err;  // the option given beats the file
  r = RunCli("run flat --duration 1 --set duration=0.5");
  EXPECT_NEAR(sim_time(r), 0.5, 0.04) << r.err;  // --set beats the option
  std::filesystem::remove_all(dir);

  r = RunCli("run --set sim.substeps=8 flat --duration 0.5");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(sim_time(r), 0.5, 0.04);
}

// a physics step the contacts cannot resolve is refused (it used to run and report a fall with
// the feet 9.8 m deep); an unstable run exits 3 and says why.
TEST(RunCli, ATooLongPhysicsStepIsRefusedAndAnUnstableRunExitsThree) {
  auto r = RunCli("run flat --set sim.control_period=1 --set sim.substeps=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("= 1 s is longer than the shortest contact time constant of this world, "
                       "0.01 s"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("use substeps >= 100"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  r = RunCli("run flat --duration 1 --set sim.substeps=3");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("use substeps >= 4"), std::string::npos) << r.err;
  EXPECT_EQ(RunCli("run flat --duration 0.5 --set sim.substeps=4").exit_code, 0);

  r = RunCli("run flat --duration 1 --set sim.max_velocity=1");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("unstable simulation: velocity blow-up"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).value("status", ""), "unstable");
}

// integers are decimal ("010" is ten, "0x10" and "-1" for a seed are refused), sizes are bounded,
// a folder is no config file, and a bad course parameter is refused before any model is trained.
TEST(RunCli, StrictIntegersBoundedSizesAndNothingWrittenBeforeARefusal) {
  auto r = RunCli("cpg --gait wave --steps 010");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 11);  // header and 10 ticks, not 8
  r = RunCli("cpg --gait wave --steps 0x10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--steps: expects a decimal integer in [0, 1000000], got '0x10'"),
            std::string::npos)
      << r.err;
  r = RunCli("cpg --gait wave --steps 100000000");  // used to end in bad_alloc
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("must be in [0, 1000000], got '100000000'"), std::string::npos) << r.err;
  r = RunCli("run flat --seed -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--seed: must be in [0, "), std::string::npos) << r.err;

  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_run_cli_fresh";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  r = RunCli("run flat --config " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is not a regular file"), std::string::npos) << r.err;
  r = RunCli("run flat --controller adaptive --param friction=99", "cd " + dir.string() + " &&");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("friction must be in [0.05, 5], got 99"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // nothing written here
  std::filesystem::remove_all(dir);
}

// a video name that starts with '-' is a file name for ffmpeg, not an option.
TEST(RunCli, AVideoNameStartingWithADashIsAFile) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_run_cli_dash_video";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto r = RunCli("run flat --duration 0.5 --width 160 --height 120 --video=-x.mp4",
                  "cd " + dir.string() + " &&");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(dir / "-x.mp4"), 0u);
  EXPECT_FALSE(std::filesystem::exists(dir / "-x.mp4.tmp"));
  std::filesystem::remove_all(dir);
}

// live plots: a bad signal name is refused before the trial runs, naming it and listing the
// columns, and nothing is written; the option needs a video or snapshots; a good one draws.
TEST(RunCli, VideoPlotRefusesABadSignalAndNeedsAVideo) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_run_cli_video_plot";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto r = RunCli("run flat --duration 0.5 --width 160 --height 120 --video " +
                  (dir / "v.mp4").string() + " --out " + (dir / "out").string() +
                  " --video-plot cmd_TR0,no_such_signal");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'no_such_signal'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("time_s, x, y"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  r = RunCli("run flat --duration 0.5 --video-plot cmd_TR0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("give --video or --snapshots"), std::string::npos) << r.err;
  r = RunCli("run flat --duration 0.5 --width 160 --height 120 --video " +
             (dir / "v.mp4").string() + " --video-plot cmd_TR0+cmd_CR0 --video-plot z");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(dir / "v.mp4"), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sarnwalk
