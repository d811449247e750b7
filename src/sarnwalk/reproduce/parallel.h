#pragma once
// ParallelFor(n, jobs, f): f(0) ... f(n - 1) on `jobs` threads (0 = all cores), each index once;
// the caller stores results by index, so they do not depend on the number of threads. The first
// exception thrown by f is re-thrown in the calling thread once the workers have stopped.
#include <functional>

namespace sarnwalk::reproduce {

void ParallelFor(int n, int jobs, const std::function<void(int)>& f);

}  // namespace sarnwalk::reproduce
