#include "sarnwalk/experiment/sweep.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/version.h"
#include "support/robot.h"
#include "support/user_error.h"

namespace sarnwalk::experiment {
namespace {

const std::string& Robot() { return testing::RobotXml(); }

std::vector<SweepTrial> Plan() {
  std::vector<SweepTrial> plan;
  for (int seed = 1; seed <= 3; ++seed) {
    SweepTrial t;
    t.id = "rough_" + std::to_string(seed);
    t.labels = {{"course", "rough"}};
    t.params.course = "rough";
    t.params.duration = 2.0;
    t.params.seed = seed;
    plan.push_back(t);
  }
  SweepTrial bad;
  bad.id = "bad";
  bad.labels = {{"course", "nowhere"}};
  bad.params.course = "nowhere";
  plan.push_back(bad);
  return plan;
}

// the summary without the wall-clock fields (and the checksum, which covers them)
nlohmann::json Reproducible(nlohmann::json j) {
  j.erase("wall_time_s");
  j.erase("realtime_factor");
  j.erase("checksum");
  return j;
}

// the record text with the checksum RunSweep gives it (texts that are no JSON object unchanged)
std::string Checksummed(const std::string& text) {
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) return text;
  j["checksum"] = RecordChecksum(j);
  return j.dump();
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfJobs) {
  const std::string robot = Robot();
  const auto one = RunSweep(Plan(), robot, 1, "");
  const auto two = RunSweep(Plan(), robot, 2, "");
  ASSERT_EQ(one.size(), 4u);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].id, Plan()[i].id);
    EXPECT_EQ(Reproducible(one[i].summary), Reproducible(two[i].summary)) << one[i].id;
  }
  for (int i = 0; i < 3; ++i) EXPECT_GT(one[i].summary["ticks"].get<long>(), 50) << one[i].id;
}

TEST(Sweep, AFailedTrialIsRecordedAndTheOthersRun) {
  const auto records = RunSweep(Plan(), Robot(), 2, "");
  EXPECT_EQ(records[3].summary["status"], "error");
  EXPECT_NE(records[3].summary["reason"].get<std::string>().find("unknown course 'nowhere'"),
            std::string::npos);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(records[i].summary["status"], "ok");
}

TEST(Sweep, ARerunReusesFinishedRecords) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_sweep_test";
  std::filesystem::remove_all(dir);
  const std::string robot = Robot();
  const auto first = RunSweep(Plan(), robot, 2, dir);
  for (const auto& r : first) {
    EXPECT_FALSE(r.reused);
    EXPECT_TRUE(std::filesystem::exists(dir / (r.id + ".json")));
  }
  auto plan = Plan();
  plan[1].params.duration = 3.0;  // changed parameters: that trial runs again
  const auto second = RunSweep(plan, robot, 2, dir);
  EXPECT_TRUE(second[0].reused);
  EXPECT_FALSE(second[1].reused);
  EXPECT_TRUE(second[2].reused);
  EXPECT_FALSE(second[3].reused);  // the trial that ended in an error runs again
  EXPECT_EQ(second[3].summary.value("status", ""), "error");
  EXPECT_EQ(second[0].summary, first[0].summary);
  // and it knows the code it ran with
  EXPECT_EQ(second[0].summary["params"]["sarnwalk_commit"], kCommit);
  EXPECT_EQ(second[0].summary["provenance"]["commit"], kCommit);
  // the record knows the course's resolved parameters and the robot model it ran with
  EXPECT_EQ(second[0].summary["params"]["course_resolved"]["max_height"].get<double>(), 0.08);
  EXPECT_EQ(second[0].summary["params"]["models_fnv1a"], "none");
  // another robot model text: nothing is reused
  const auto third = RunSweep(Plan(), robot + "<!-- changed -->\n", 2, dir);
  for (const auto& r : third) EXPECT_FALSE(r.reused) << r.id;
  std::filesystem::remove_all(dir);
}

// found by fuzz/record_fuzz.cc: a record with the trial's "params" was reused whatever else it
// held, and the tables then read it as RunSweep writes it: without "labels" TrialsCsv indexed a
// missing key of a const JSON object (an assertion, undefined behaviour without asserts), and a
// "status" or "success" of another type threw a JSON type error (exit 1, not a rerun).
TEST(Sweep, OnlyARecordAsTheSweepWritesItIsReused) {
  const nlohmann::json params = {{"course", "flat"}, {"seed", 1}};
  const std::string good =
      R"({"params": {"course": "flat", "seed": 1}, "status": "ok", "success": true,
          "labels": {"course": "flat"}, "reason": "", "fell": false, "traverse_time_s": 12.5})";
  const auto reused = ReusableRecord(Checksummed(good), params);
  ASSERT_TRUE(reused.has_value());
  EXPECT_FALSE(ReusableRecord(good, params));  // no checksum
  std::string edited = Checksummed(good);
  edited.replace(edited.find("12.5"), 4, "11.5");
  EXPECT_FALSE(ReusableRecord(edited, params));  // the checksum no longer matches
  EXPECT_EQ((*reused)["traverse_time_s"], 12.5);
  EXPECT_FALSE(
      ReusableRecord(Checksummed(good), {{"course", "flat"}, {"seed", 2}}));  // another trial
  // a trial that ended in an error is run again, but its record is its result (--aggregate)
  std::string failed = good;
  failed.replace(failed.find("\"ok\""), 4, "\"error\"");
  EXPECT_FALSE(ReusableRecord(Checksummed(failed), params));
  EXPECT_TRUE(MatchingRecord(Checksummed(failed), params));
  EXPECT_FALSE(MatchingRecord(Checksummed(failed), {{"course", "flat"}, {"seed", 2}}));
  for (
      const char* bad :
      {R"({"params": {"course": "flat", "seed": 1}, "status": "ok", "success": true})",
       R"({"params": {"course": "flat", "seed": 1}, "status": 1, "success": true, "labels": {}})",
       R"({"params": {"course": "flat", "seed": 1}, "status": "ok", "success": "yes", "labels": {}})",
       R"({"params": {"course": "flat", "seed": 1}, "status": "ok", "success": true, "labels": {"course": 3}})",
       R"({"params": {"course": "flat", "seed": 1}, "status": "ok", "success": true, "labels": {}, "reason": 0})",
       R"({"params": {"course": "flat", "seed": 1}, "status": "ok", "success": true, "labels": {}, "fell": 0})",
       R"([{"params": {"course": "flat", "seed": 1}}])", R"({"params": )", ""}) {
    EXPECT_FALSE(ReusableRecord(Checksummed(bad), params)) << bad;
  }
  // what the tables make of a reused record
  ExperimentResult result;
  result.records.push_back({.id = "flat_1", .summary = *reused, .reused = true});
  EXPECT_NE(TrialsCsv(result).find("flat_1,flat,,ok,1,12.5"), std::string::npos)
      << TrialsCsv(result);
}

TEST(Experiments, CourseParametersComeAfterTheConditionsOwn) {
  ExperimentParams e;
  e.course_params = {"friction=2", "layer=0"};
  EXPECT_EQ(WithCourseParams({"max_height=0.08", "elasticity=5"}, e),
            (std::vector<std::string>{"max_height=0.08", "elasticity=5", "friction=2", "layer=0"}));
  e.course_params = {"elasticity=2"};
  EXPECT_THROW(WithCourseParams({"elasticity=5"}, e), UserError);
  EXPECT_EQ(WithCourseParams({}, e), e.course_params);
}

TEST(Experiments, RegistryAndConditionSummaries) {
  EXPECT_EQ(ExperimentNames(), "behaviours, elastic-terrain, gap-width, generalization, sweep");
  EXPECT_THROW(FindExperiment("jumping"), UserError);
  // a tiny elastic-terrain plan: 7 arms (2 models x 3 rules, and none) x (rough, flat) x 3
  // elasticities x 1 trial, with the control models
  ExperimentParams p;
  p.trials = 1;
  const ModelProvider none = [](const std::string&) {
    return std::shared_ptr<const forward_model::LegModels>();
  };
  const auto plan = FindExperiment("elastic-terrain").plan(p, none);
  ASSERT_EQ(plan.size(), 42u);
  EXPECT_EQ(plan[0].params.gait, "tetrapod");
  EXPECT_EQ(plan[0].params.course_params[1], "elasticity=1");
  EXPECT_EQ(plan[0].params.reflex.rule, "dead-band");
  EXPECT_EQ(plan[0].labels.at("course"), "rough");
  EXPECT_EQ(plan[3].labels.at("course"), "flat");
  EXPECT_EQ(plan[3].params.duration, 60.0);
  EXPECT_FALSE(plan[3].params.stop_at_goal);
  // the same rule with the same parameters for both models, and the same seed for every arm
  const auto& an = plan[18];
  EXPECT_EQ(an.labels.at("forward_model"), "adaptive-neuron");
  EXPECT_EQ(an.labels.at("reflex_rule"), "dead-band");
  EXPECT_EQ(an.params.seed, plan[0].params.seed);
  control::ReflexParams sarn_reflex = plan[0].params.reflex, an_reflex = an.params.reflex;
  EXPECT_EQ(io::ToJson(Flatten(an_reflex)), io::ToJson(Flatten(sarn_reflex)));
  EXPECT_EQ(plan[36].labels.at("forward_model"), "none");
  EXPECT_EQ(plan[36].labels.at("reflex_rule"), "none");
  // the rule is a factor: an override is refused
  p.sets = {"reflex.rule_sarn=manoonpong2013"};
  EXPECT_THROW(FindExperiment("elastic-terrain").plan(p, none), UserError);
}

TEST(Experiments, TheTrialsCsvGivesEveryFailureAReason) {
  ExperimentResult r;
  r.records.push_back({"ok",
                       {{"labels", {{"course", "rough"}}},
                        {"seed", 1},
                        {"status", "ok"},
                        {"success", true},
                        {"traverse_time_s", 42.5},
                        {"distance_m", 1.8},
                        {"fell", false},
                        {"reason", ""},
                        {"sim_time_s", 42.5}},
                       false});
  r.records.push_back({"late",
                       {{"labels", {{"course", "rough"}}},
                        {"seed", 2},
                        {"status", "ok"},
                        {"success", false},
                        {"traverse_time_s", nullptr},
                        {"distance_m", 0.5},
                        {"fell", false},
                        {"reason", ""},
                        {"sim_time_s", 300}},
                       false});
  r.records.push_back({"fell",
                       {{"labels", {{"course", "rough"}}},
                        {"seed", 3},
                        {"status", "ok"},
                        {"success", false},
                        {"traverse_time_s", nullptr},
                        {"distance_m", 0.2},
                        {"fell", true},
                        {"reason", "fell: body tilt beyond 60 deg"},
                        {"sim_time_s", 12}},
                       false});
  const std::string csv = TrialsCsv(r);
  EXPECT_NE(csv.find("ok,rough,1,ok,1,42.5,1.8,0,,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("late,rough,2,ok,0,,0.5,0,timeout: goal not reached in 300 s,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("fell,rough,3,ok,0,,0.2,1,fell: body tilt beyond 60 deg,\n"),
            std::string::npos)
      << csv;
}

// a records folder that cannot be made is refused before the first trial; a record that cannot be
// written (here: its path is a folder) stops the sweep with a UserError in the calling thread,
// with any number of jobs (it used to end the process through std::terminate).
TEST(Sweep, ARecordThatCannotBeWrittenIsAnErrorNotACrash) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_sweep_unwritable";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  io::WriteFileAtomic(dir / "a_file", "x");
  EXPECT_THROW(RunSweep(Plan(), Robot(), 2, dir / "a_file" / "records"), UserError);
  std::filesystem::create_directories(dir / "records" / "rough_2.json");  // a folder in the way
  for (int jobs : {1, 2}) {
    const std::string error =
        testing::ErrorOf([&] { RunSweep(Plan(), Robot(), jobs, dir / "records"); });
    EXPECT_NE(error.find("rough_2.json"), std::string::npos) << jobs << " jobs: '" << error << "'";
  }
  std::filesystem::remove_all(dir);
}

// a second sweep on a records folder in use fails at once (two experiments on one --out used to
// mix their records); the temporary files a killed sweep left are removed.
TEST(Sweep, ARecordsFolderIsLockedAndStaleTemporariesAreRemoved) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_sweep_lock";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  io::WriteFileAtomic(dir / "rough_1.json.tmp.12345", "half a record");
  {
    const io::DirectoryLock other(dir);  // as another process would hold it
    const std::string error = testing::ErrorOf([&] { RunSweep(Plan(), Robot(), 2, dir); });
    EXPECT_NE(error.find("is in use by another sarnwalk"), std::string::npos) << error;
    EXPECT_FALSE(std::filesystem::exists(dir / "rough_1.json"));
  }
  RunSweep(Plan(), Robot(), 2, dir);
  EXPECT_TRUE(std::filesystem::exists(dir / "rough_1.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "rough_1.json.tmp.12345"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sarnwalk::experiment
