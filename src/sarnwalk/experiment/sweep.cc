#include "sarnwalk/experiment/sweep.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/serial.h"
#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/course.h"
#include "sarnwalk/version.h"

namespace sarnwalk::experiment {
namespace {

// what every trial of a sweep shares: the robot model and the hashes of it and of the forward
// models (computed once per model set), and the records folder ("" = none).
struct SweepContext {
  const std::string& robot_xml;
  std::string robot_hash;
  std::map<const forward_model::LegModels*, std::string> models_hash;
  std::filesystem::path records;
};

// the parameters that make a trial what it is (for reuse checks): the trial parameters, the
// course's resolved parameters (so a changed course default is a different trial; null for a trial
// that does not resolve), and hashes of the robot model text and of the forward models (a
// retrained model is a different trial).
nlohmann::json ParamsJson(const SweepTrial& t, const ResolvedTrial* trial,
                          const SweepContext& ctx) {
  TrialParams p = t.params;
  nlohmann::json j = io::ToJson(Flatten(p));
  j["course_params"] = t.params.course_params;
  j["course_resolved"] = trial ? io::ToJson(trial->course->Fields()) : nlohmann::json();
  j["robot_fnv1a"] = ctx.robot_hash;
  const auto* m = t.params.models.get();
  j["models_fnv1a"] = m ? ctx.models_hash.at(m) : "none";
  j["sarnwalk_commit"] = kCommit;  // the code that ran it (version.h)
  j["labels"] = t.labels;
  return j;
}

// the summary of a trial run now: SummaryJson, or status "error" with the reason if it threw.
nlohmann::json RunForSummary(const std::optional<ResolvedTrial>& trial, const std::string& error,
                             const std::string& robot_xml) {
  std::string reason = error;
  if (trial) {
    try {
      return nlohmann::json::parse(SummaryJson(*trial, RunTrial(*trial, robot_xml)));
    } catch (const std::exception& e) {
      reason = e.what();
    }
  }
  return {{"status", "error"}, {"reason", reason}, {"success", false}};
}

// a trial resolved (nullopt and the reason if it does not resolve) and its parameters.
struct PreparedTrial {
  std::optional<ResolvedTrial> trial;
  std::string error;
  nlohmann::json params;
  std::filesystem::path file;  // its record; "" without a records folder
};

PreparedTrial Prepare(const SweepTrial& t, const SweepContext& ctx) {
  PreparedTrial p;
  try {
    p.trial.emplace(ResolveTrial(t.params));
  } catch (const std::exception& e) {
    p.error = e.what();  // a bad trial is recorded with its reason
  }
  p.params = ParamsJson(t, p.trial ? &*p.trial : nullptr, ctx);
  p.file = ctx.records.empty() ? "" : ctx.records / (t.id + ".json");
  return p;
}

// the record in `file` that `accept` (MatchingRecord, ReusableRecord) takes for `params`, if any.
std::optional<nlohmann::json> ReadRecord(
    const std::filesystem::path& file, const nlohmann::json& params,
    std::optional<nlohmann::json> (*accept)(std::string_view, const nlohmann::json&)) {
  if (file.empty() || !std::filesystem::exists(file)) return std::nullopt;
  try {
    return accept(io::ReadFile(file), params);
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable file: as if there were none
  }
}

// one trial of a sweep: its record reused if there is one to reuse, else run and written.
SweepRecord RunSweepTrial(const SweepTrial& t, const SweepContext& ctx) {
  SweepRecord rec;
  rec.id = t.id;
  PreparedTrial p = Prepare(t, ctx);
  if (auto old = ReadRecord(p.file, p.params, &ReusableRecord)) {
    rec.summary = std::move(*old);
    rec.reused = true;
    return rec;
  }
  rec.summary = RunForSummary(p.trial, p.error, ctx.robot_xml);
  rec.summary["id"] = t.id;
  rec.summary["labels"] = t.labels;
  rec.summary["params"] = p.params;
  rec.summary["checksum"] = RecordChecksum(rec.summary);
  if (!p.file.empty()) io::WriteFileAtomic(p.file, rec.summary.dump(1) + "\n");
  return rec;
}

// the hashes of the robot model and of every set of forward models of `trials`.
SweepContext MakeContext(const std::vector<SweepTrial>& trials, const std::string& robot_xml,
                         const std::filesystem::path& records) {
  SweepContext ctx{robot_xml, HexU64(Fnv1a64(robot_xml)), {}, records};
  for (const SweepTrial& t : trials) {
    const forward_model::LegModels* m = t.params.models.get();
    if (m != nullptr && !ctx.models_hash.count(m)) {
      ctx.models_hash[m] = HexU64(Fnv1a64(forward_model::SerializeLegModels(*m)));
    }
  }
  return ctx;
}

// the trials of `shard` (all without one), in plan order.
std::vector<SweepTrial> TrialsOf(const std::vector<SweepTrial>& trials,
                                 const std::optional<Shard>& shard) {
  if (!shard) return trials;
  std::vector<SweepTrial> mine;
  for (size_t i = 0; i < trials.size(); ++i) {
    if (InShard(i, *shard)) mine.push_back(trials[i]);
  }
  return mine;
}

// runs `trials` on `jobs` threads (RunSweep without the folder's locks).
std::vector<SweepRecord> RunTrials(const std::vector<SweepTrial>& trials, const SweepContext& ctx,
                                   int jobs, const std::function<void(int, int)>& progress) {
  std::vector<SweepRecord> out(trials.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const int total = static_cast<int>(trials.size());
  // a record that cannot be written stops the sweep: the first such error is kept, the workers
  // take no further trial, and it is raised in the calling thread once they have all stopped
  std::exception_ptr write_error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      for (size_t i = next++; i < trials.size(); i = next++) {
        out[i] = RunSweepTrial(trials[i], ctx);
        const int d = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          progress(d, total);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!write_error) write_error = std::current_exception();
      next = trials.size();
    }
  };
  const int n = std::min(EffectiveJobs(jobs), std::max(1, total));
  std::vector<std::thread> threads;
  for (int k = 1; k < n; ++k) threads.emplace_back(work);
  work();
  for (auto& th : threads) th.join();
  if (write_error) std::rethrow_exception(write_error);
  return out;
}

}  // namespace

std::string RecordChecksum(const nlohmann::json& record) {
  nlohmann::json rest = record;
  if (rest.is_object()) rest.erase("checksum");
  return HexU64(Fnv1a64(rest.dump()));
}

std::optional<nlohmann::json> MatchingRecord(std::string_view text, const nlohmann::json& params) {
  auto old = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!old.is_object()) return std::nullopt;
  const auto has = [&](const char* key, nlohmann::json::value_t type, bool required) {
    const auto it = old.find(key);
    if (it == old.end()) return !required;
    return it->type() == type;
  };
  using Type = nlohmann::json::value_t;
  if (!has("status", Type::string, true) || !has("success", Type::boolean, true) ||
      !has("labels", Type::object, true) || !has("reason", Type::string, false) ||
      !has("fell", Type::boolean, false)) {
    return std::nullopt;
  }
  for (const auto& [name, value] : old["labels"].items()) {
    if (!value.is_string()) return std::nullopt;
  }
  if (!old.contains("checksum") || old["checksum"] != RecordChecksum(old)) return std::nullopt;
  if (!old.contains("params") || old["params"] != params) return std::nullopt;
  return old;
}

std::optional<nlohmann::json> ReusableRecord(std::string_view text, const nlohmann::json& params) {
  auto old = MatchingRecord(text, params);
  if (old && (*old)["status"] != "ok")
    return std::nullopt;  // an error or unstable trial runs again
  return old;
}

int EffectiveJobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<SweepRecord> RunSweep(const std::vector<SweepTrial>& trials,
                                  const std::string& robot_xml, int jobs, const SweepFolder& folder,
                                  const std::function<void(int, int)>& progress) {
  const std::vector<SweepTrial> mine = TrialsOf(trials, folder.shard);
  std::vector<std::unique_ptr<io::DirectoryLock>> locks;  // held for the whole sweep
  if (!folder.records.empty()) {
    io::RequireWritableDirectory(folder.records);
    locks = LockRecords(folder.records, folder.shard);
    std::set<std::string> files;  // a shard removes only its own trials' temporaries
    for (const SweepTrial& t : mine) files.insert(t.id + ".json");
    locks.back()->RemoveStaleTemporaries(
        [&](const std::string& file) { return !folder.shard || files.count(file) > 0; });
  }
  return RunTrials(mine, MakeContext(mine, robot_xml, folder.records), jobs, progress);
}

CollectedSweep CollectSweep(const std::vector<SweepTrial>& trials, const std::string& robot_xml,
                            const std::filesystem::path& records) {
  const SweepContext ctx = MakeContext(trials, robot_xml, records);
  CollectedSweep out;
  for (const SweepTrial& t : trials) {
    const PreparedTrial p = Prepare(t, ctx);
    if (auto record = ReadRecord(p.file, p.params, &MatchingRecord)) {
      out.records.push_back({t.id, std::move(*record), true});
    } else {
      (std::filesystem::exists(p.file) ? out.foreign : out.missing).push_back(t.id);
    }
  }
  return out;
}

}  // namespace sarnwalk::experiment
