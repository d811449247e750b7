#include "sarnwalk/experiment/shard.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/experiment/sweep.h"
#include "sarnwalk/io/files.h"
#include "support/robot.h"
#include "support/user_error.h"

namespace sarnwalk::experiment {
namespace {

using testing::ErrorOf;

TEST(Shard, EveryTrialIsInExactlyOneShard) {
  for (int n = 1; n <= 7; ++n) {
    for (size_t trials : {0u, 1u, 6u, 7u, 8u, 29u}) {
      std::vector<int> owners(trials, 0);
      for (int k = 0; k < n; ++k) {
        for (size_t i = 0; i < trials; ++i) owners[i] += InShard(i, {k, n}) ? 1 : 0;
      }
      for (size_t i = 0; i < trials; ++i) EXPECT_EQ(owners[i], 1) << i << " of N=" << n;
    }
  }
  // the rule itself: trial i (plan order) in shard i mod N
  EXPECT_TRUE(InShard(9, {2, 7}));
  EXPECT_FALSE(InShard(9, {3, 7}));
}

// a sweep of three tiny trials
std::vector<SweepTrial> TinyPlan(int n) {
  std::vector<SweepTrial> plan;
  for (int seed = 1; seed <= n; ++seed) {
    SweepTrial t;
    t.id = "flat_" + std::to_string(seed);
    t.labels = {{"course", "flat"}};
    t.params.duration = 0.05;
    t.params.seed = static_cast<std::uint64_t>(seed);
    plan.push_back(t);
  }
  return plan;
}

TEST(Shard, AShardRunsItsTrialsWhateverTheNumberOfJobs) {
  const auto plan = TinyPlan(5);
  for (int jobs : {1, 2, 3}) {
    std::set<std::string> all;
    for (int k = 0; k < 3; ++k) {
      std::vector<std::string> ids;
      for (const auto& r :
           RunSweep(plan, testing::RobotXml(), jobs, SweepFolder("", Shard{k, 3}))) {
        ids.push_back(r.id);
        all.insert(r.id);
      }
      const std::map<int, std::vector<std::string>> expected = {
          {0, {"flat_1", "flat_4"}}, {1, {"flat_2", "flat_5"}}, {2, {"flat_3"}}};
      EXPECT_EQ(ids, expected.at(k)) << "shard " << k << ", " << jobs << " jobs";
    }
    EXPECT_EQ(all.size(), plan.size());
  }
}

TEST(Shard, ParsesKOfNAndNamesTheValidRange) {
  EXPECT_EQ(ParseShard("0/1"), (Shard{0, 1}));
  EXPECT_EQ(ParseShard("3/4"), (Shard{3, 4}));
  EXPECT_EQ(ShardText({3, 4}), "3/4");
  EXPECT_EQ(ShardLockName({3, 4}), ".lock-3-of-4");
  const std::pair<const char*, const char*> bad[] = {
      {"4/4", "'4/4': the shard K must be in [0, 3] (0-based)"},
      {"1/0", "'1/0': the shard count N must be in [1, 100000]"},
      {"-1/3", "the shard K must be in [0, 2]"},
      {"1/100001", "the shard count N must be in [1, 100000]"},
      {"x", "--shard must be K/N (shard K of N, K in [0, N-1], N in [1, 100000]), got 'x'"},
      {"1/2/3", "the shard count N must be in"},
      {"", "--shard must be K/N"},
      {" 1/2", "the shard K must be in [0, 1]"}};
  for (const auto& [text, message] : bad) {
    const std::string error = ErrorOf([&] { ParseShard(text); });
    EXPECT_NE(error.find(message), std::string::npos) << text << ": " << error;
  }
}

// ShardFromEnvironment on the variables `env`
std::optional<Shard> FromEnv(const std::map<std::string, std::string>& env) {
  return ShardFromEnvironment([&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

TEST(Shard, TheSlurmArrayTaskGivesTheShard) {
  EXPECT_FALSE(FromEnv({}).has_value());  // not in a job array
  EXPECT_EQ(FromEnv({{"SLURM_ARRAY_TASK_ID", "2"},
                     {"SLURM_ARRAY_TASK_MIN", "0"},
                     {"SLURM_ARRAY_TASK_MAX", "3"},
                     {"SLURM_ARRAY_TASK_COUNT", "4"}}),
            (Shard{2, 4}));
  // --array=1-5: 1-based ids, count from MIN..MAX without COUNT
  EXPECT_EQ(FromEnv({{"SLURM_ARRAY_TASK_ID", "1"},
                     {"SLURM_ARRAY_TASK_MIN", "1"},
                     {"SLURM_ARRAY_TASK_MAX", "5"}}),
            (Shard{0, 5}));
  // --array=10-20:5: tasks 10, 15, 20
  EXPECT_EQ(FromEnv({{"SLURM_ARRAY_TASK_ID", "15"},
                     {"SLURM_ARRAY_TASK_MIN", "10"},
                     {"SLURM_ARRAY_TASK_MAX", "20"},
                     {"SLURM_ARRAY_TASK_STEP", "5"},
                     {"SLURM_ARRAY_TASK_COUNT", "3"}}),
            (Shard{1, 3}));
  const std::map<std::string, std::string> bad[] = {
      {{"SLURM_ARRAY_TASK_ID", "x2"}},
      {{"SLURM_ARRAY_TASK_ID", "2"}},  // no MIN, no COUNT
      {{"SLURM_ARRAY_TASK_ID", "4"},   // --array=1,4,9: a list, not a range
       {"SLURM_ARRAY_TASK_MIN", "1"},
       {"SLURM_ARRAY_TASK_MAX", "9"},
       {"SLURM_ARRAY_TASK_COUNT", "3"}},
      {{"SLURM_ARRAY_TASK_ID", "0"},
       {"SLURM_ARRAY_TASK_MIN", "1"},
       {"SLURM_ARRAY_TASK_COUNT", "2"}},
      {{"SLURM_ARRAY_TASK_ID", "3"},
       {"SLURM_ARRAY_TASK_MIN", "0"},
       {"SLURM_ARRAY_TASK_COUNT", "2"}}};
  for (const auto& env : bad) {
    const std::string error = ErrorOf([&] { FromEnv(env); });
    EXPECT_NE(error.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << error;
  }
  EXPECT_NE(ErrorOf([&] { FromEnv(bad[2]); }).find("pass --shard K/N"), std::string::npos);
}

TEST(Shard, ShardsShareARecordsFolderAndASecondProcessOfOneShardIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_shard_locks";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    const auto zero = LockRecords(dir, Shard{0, 2});
    const auto one = LockRecords(dir, Shard{1, 2});  // another shard of the array: fine
    std::string error = ErrorOf([&] { LockRecords(dir, Shard{0, 2}); });
    EXPECT_NE(error.find(".lock-0-of-2"), std::string::npos) << error;
    error = ErrorOf([&] { LockRecords(dir, std::nullopt); });  // an unsharded sweep
    EXPECT_NE(error.find("is in use by another sarnwalk"), std::string::npos) << error;
    error = ErrorOf([&] { LockRecords(dir, Shard{0, 3}); });  // shards of another count
    EXPECT_NE(error.find("being filled by shards of 2"), std::string::npos) << error;
  }
  {
    const auto whole = LockRecords(dir, std::nullopt);
    EXPECT_NE(ErrorOf([&] { LockRecords(dir, Shard{0, 3}); }).find("in use"), std::string::npos);
  }
  EXPECT_EQ(LockRecords(dir, Shard{0, 3}).size(), 2u);  // all released
  std::filesystem::remove_all(dir);
}

// a shard removes the temporaries of its own trials only (the others' may be being written)
TEST(Shard, AShardRemovesOnlyItsOwnTemporaries) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_shard_tmp";
  std::filesystem::remove_all(dir);
  io::WriteFileAtomic(dir / "flat_1.json.tmp.123", "x");
  io::WriteFileAtomic(dir / "flat_2.json.tmp.123", "x");
  RunSweep(TinyPlan(2), testing::RobotXml(), 1, SweepFolder(dir, Shard{0, 2}));
  EXPECT_FALSE(std::filesystem::exists(dir / "flat_1.json.tmp.123"));
  EXPECT_TRUE(std::filesystem::exists(dir / "flat_2.json.tmp.123"));
  EXPECT_TRUE(std::filesystem::exists(dir / "flat_1.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "flat_2.json"));
  std::filesystem::remove_all(dir);
}

// experiment sweep on flat ground, short trials without forward models (no model needed)
ExperimentParams TinySweep() {
  ExperimentParams e;
  e.trials = 2;
  e.jobs = 2;
  e.duration = 0.1;
  e.course = "flat";
  e.grid = {"forward_model=none", "course.friction=1,2"};
  return e;
}

const ModelProvider kNoModels = [](const std::string&) {
  return std::shared_ptr<const forward_model::LegModels>();
};

TEST(Aggregate, ShardsAggregatedEqualASingleRunAndMissingTrialsAreListed) {
  const auto base = std::filesystem::temp_directory_path() / "sarnwalk_aggregate_test";
  std::filesystem::remove_all(base);
  const auto& sweep = FindExperiment("sweep");
  const std::string robot = testing::RobotXml();
  const auto single = RunExperiment(sweep, TinySweep(), kNoModels, robot, {base / "single"});
  for (int k = 0; k < 3; ++k) {
    const auto part =
        RunExperiment(sweep, TinySweep(), kNoModels, robot, {base / "records", {}, Shard{k, 3}});
    EXPECT_TRUE(part.conditions.empty());  // a shard has no tables
    EXPECT_EQ(part.records.size(), k == 0 ? 2u : 1u);
  }
  auto all = AggregateExperiment(sweep, TinySweep(), kNoModels, robot, base / "records");
  EXPECT_TRUE(all.missing.empty());
  EXPECT_TRUE(all.foreign.empty());
  EXPECT_EQ(TrialsCsv(all.result), TrialsCsv(single));
  EXPECT_EQ(ConditionsJson(all.result), ConditionsJson(single));
  ASSERT_EQ(all.result.conditions.size(), 2u);
  EXPECT_EQ(all.result.conditions[1].labels,
            (std::vector<std::pair<std::string, std::string>>{{"forward_model", "none"},
                                                              {"course.friction", "2"}}));
  // one record gone: listed, no conditions
  std::filesystem::remove(base / "records" / "flat_forward_model=none_course.friction=2_1.json");
  all = AggregateExperiment(sweep, TinySweep(), kNoModels, robot, base / "records");
  EXPECT_EQ(all.missing, std::vector<std::string>{"flat_forward_model=none_course.friction=2_1"});
  EXPECT_TRUE(all.result.conditions.empty());
  // records made with other parameters are refused
  ExperimentParams longer = TinySweep();
  longer.duration = 0.2;
  all = AggregateExperiment(sweep, longer, kNoModels, robot, base / "records");
  EXPECT_EQ(all.foreign.size(), 3u);
  EXPECT_EQ(all.missing.size(), 1u);
  std::filesystem::remove_all(base);
}

}  // namespace
}  // namespace sarnwalk::experiment
