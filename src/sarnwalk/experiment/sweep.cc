#include "sarnwalk/experiment/sweep.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "sarnwalk/common/error.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"

namespace sarnwalk::experiment {
namespace {

// the parameters that make a trial what it is (for reuse checks).
nlohmann::json ParamsJson(const SweepTrial& t) {
  TrialParams p = t.params;
  nlohmann::json j = io::ToJson(Flatten(p));
  j["course_params"] = t.params.course_params;
  j["labels"] = t.labels;
  return j;
}

}  // namespace

int EffectiveJobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<SweepRecord> RunSweep(const std::vector<SweepTrial>& trials, const std::string& robot_xml,
                                  int jobs, const std::filesystem::path& records,
                                  const std::function<void(int, int)>& progress) {
  std::vector<SweepRecord> out(trials.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const int total = static_cast<int>(trials.size());

  auto work = [&] {
    for (size_t i = next++; i < trials.size(); i = next++) {
      const SweepTrial& t = trials[i];
      SweepRecord& rec = out[i];
      rec.id = t.id;
      const nlohmann::json params = ParamsJson(t);
      const std::filesystem::path file = records.empty() ? "" : records / (t.id + ".json");
      if (!file.empty() && std::filesystem::exists(file)) {
        try {
          auto old = nlohmann::json::parse(io::ReadFile(file));
          if (old.value("params", nlohmann::json()) == params) {
            rec.summary = std::move(old);
            rec.reused = true;
          }
        } catch (const std::exception&) {
          // unreadable record: run the trial again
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
        if (!file.empty()) io::WriteFileAtomic(file, rec.summary.dump(1) + "\n");
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d, total);
      }
    }
  };
  const int n = std::min(EffectiveJobs(jobs), std::max(1, total));
  std::vector<std::thread> threads;
  for (int k = 1; k < n; ++k) threads.emplace_back(work);
  work();
  for (auto& th : threads) th.join();
  return out;
}

}  // namespace sarnwalk::experiment
