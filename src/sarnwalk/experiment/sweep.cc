#include "sarnwalk/experiment/sweep.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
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

// one trial of a sweep: its record reused if there is one to reuse, else run and written.
SweepRecord RunSweepTrial(const SweepTrial& t, const SweepContext& ctx) {
  SweepRecord rec;
  rec.id = t.id;
  std::optional<ResolvedTrial> trial;
  std::string error;
  try {
    trial.emplace(ResolveTrial(t.params));
  } catch (const std::exception& e) {
    error = e.what();  // a bad trial is recorded with its reason
  }
  const nlohmann::json params = ParamsJson(t, trial ? &*trial : nullptr, ctx);
  const std::filesystem::path file = ctx.records.empty() ? "" : ctx.records / (t.id + ".json");
  if (!file.empty() && std::filesystem::exists(file)) {
    try {
      if (auto old = ReusableRecord(io::ReadFile(file), params)) {
        rec.summary = std::move(*old);
        rec.reused = true;
        return rec;
      }
    } catch (const std::exception&) {
      // unreadable file: run the trial again
    }
  }
  rec.summary = RunForSummary(trial, error, ctx.robot_xml);
  rec.summary["id"] = t.id;
  rec.summary["labels"] = t.labels;
  rec.summary["params"] = params;
  rec.summary["checksum"] = RecordChecksum(rec.summary);
  if (!file.empty()) io::WriteFileAtomic(file, rec.summary.dump(1) + "\n");
  return rec;
}

}  // namespace

std::string RecordChecksum(const nlohmann::json& record) {
  nlohmann::json rest = record;
  if (rest.is_object()) rest.erase("checksum");
  return HexU64(Fnv1a64(rest.dump()));
}

std::optional<nlohmann::json> ReusableRecord(std::string_view text, const nlohmann::json& params) {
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
  if (old["status"] != "ok") return std::nullopt;  // an error or unstable trial is run again
  return old;
}

int EffectiveJobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<SweepRecord> RunSweep(const std::vector<SweepTrial>& trials,
                                  const std::string& robot_xml, int jobs,
                                  const std::filesystem::path& records,
                                  const std::function<void(int, int)>& progress) {
  std::unique_ptr<io::DirectoryLock> folder_lock;  // one sweep at a time in a records folder
  if (!records.empty()) {
    io::RequireWritableDirectory(records);
    folder_lock = std::make_unique<io::DirectoryLock>(records);
    folder_lock->RemoveStaleTemporaries();
  }
  SweepContext ctx{robot_xml, HexU64(Fnv1a64(robot_xml)), {}, records};
  for (const SweepTrial& t : trials) {
    const forward_model::LegModels* m = t.params.models.get();
    if (m != nullptr && !ctx.models_hash.count(m)) {
      ctx.models_hash[m] = HexU64(Fnv1a64(forward_model::SerializeLegModels(*m)));
    }
  }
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

}  // namespace sarnwalk::experiment
