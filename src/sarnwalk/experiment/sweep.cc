#include "sarnwalk/experiment/sweep.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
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

// the parameters that make a trial what it is (for reuse checks): the trial parameters, the
// course's resolved parameters (so a changed course default is a different trial), and hashes of
// the robot model text and of the forward models (a retrained model is a different trial).
nlohmann::json ParamsJson(const SweepTrial& t, const std::string& robot_hash,
                          const std::string& models_hash) {
  TrialParams p = t.params;
  nlohmann::json j = io::ToJson(Flatten(p));
  j["course_params"] = t.params.course_params;
  try {
    const std::unique_ptr<sim::Course> course = sim::MakeCourse(p.course, p.course_params);
    j["course_resolved"] = io::ToJson(course->Fields());
  } catch (const std::exception&) {
    j["course_resolved"] = nullptr;  // a bad course: the trial reports it
  }
  j["robot_fnv1a"] = robot_hash;
  j["models_fnv1a"] = models_hash;
  j["sarnwalk_commit"] = kCommit;  // the code that ran it (version.h)
  j["labels"] = t.labels;
  return j;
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

std::vector<SweepRecord> RunSweep(const std::vector<SweepTrial>& trials, const std::string& robot_xml,
                                  int jobs, const std::filesystem::path& records,
                                  const std::function<void(int, int)>& progress) {
  std::unique_ptr<io::DirectoryLock> folder_lock;  // one sweep at a time in a records folder
  if (!records.empty()) {
    io::RequireWritableDirectory(records);
    folder_lock = std::make_unique<io::DirectoryLock>(records);
    folder_lock->RemoveStaleTemporaries();
  }
  std::vector<SweepRecord> out(trials.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const int total = static_cast<int>(trials.size());
  const std::string robot_hash = HexU64(Fnv1a64(robot_xml));
  std::map<const forward_model::LegModels*, std::string> models_hash;  // once per model set
  for (const SweepTrial& t : trials) {
    const forward_model::LegModels* m = t.params.models.get();
    if (m != nullptr && !models_hash.count(m)) {
      models_hash[m] = HexU64(Fnv1a64(forward_model::SerializeLegModels(*m)));
    }
  }

  // a record that cannot be written stops the sweep: the first such error is kept, the workers
  // take no further trial, and it is raised in the calling thread once they have all stopped
  std::exception_ptr write_error;
  std::mutex error_mutex;
  auto run_trials = [&] {
    for (size_t i = next++; i < trials.size(); i = next++) {
      const SweepTrial& t = trials[i];
      SweepRecord& rec = out[i];
      rec.id = t.id;
      const auto* m = t.params.models.get();
      const nlohmann::json params = ParamsJson(t, robot_hash, m ? models_hash.at(m) : "none");
      const std::filesystem::path file = records.empty() ? "" : records / (t.id + ".json");
      if (!file.empty() && std::filesystem::exists(file)) {
        try {
          if (auto old = ReusableRecord(io::ReadFile(file), params)) {
            rec.summary = std::move(*old);
            rec.reused = true;
          }
        } catch (const std::exception&) {
          // unreadable file: run the trial again
        }
      }
      if (!rec.reused) {
        try {
          const TrialResult r = RunTrial(t.params, robot_xml);
          rec.summary = nlohmann::json::parse(SummaryJson(t.params, r));
        } catch (const std::exception& e) {
          rec.summary = {{"status", "error"}, {"reason", e.what()}, {"success", false}};
        }
        rec.summary["id"] = t.id;
        rec.summary["labels"] = t.labels;
        rec.summary["params"] = params;
        rec.summary["checksum"] = RecordChecksum(rec.summary);
        if (!file.empty()) io::WriteFileAtomic(file, rec.summary.dump(1) + "\n");
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d, total);
      }
    }
  };
  auto work = [&] {
    try {
      run_trials();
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
