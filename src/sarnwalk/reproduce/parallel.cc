#include "sarnwalk/reproduce/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "sarnwalk/experiment/sweep.h"

namespace sarnwalk::reproduce {

void ParallelFor(int n, int jobs, const std::function<void(int)>& f) {
  const int threads = std::max(1, std::min(n, experiment::EffectiveJobs(jobs)));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  auto worker = [&] {
    for (int i; !failed && (i = next++) < n;) {
      try {
        f(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace sarnwalk::reproduce
