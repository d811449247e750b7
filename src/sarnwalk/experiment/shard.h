#pragma once
// A sweep split over many processes, e.g. the tasks of a Slurm job array sharing one records folder
// on a shared file system. Shard K of N (K 0-based, like SLURM_ARRAY_TASK_ID of --array=0-(N-1))
// runs the trials i of the plan (0-based, in plan order) with
//     i mod N = K.
// The assignment depends on the plan alone (the experiment and its options), never on the machine,
// the number of jobs or the time: shards started with the same options run disjoint sets of
// trials that together are the whole plan.
//
// The locks in the records folder (io::DirectoryLock, flock):
//   records/.lock          exclusive for an unsharded sweep, shared for a shard: an unsharded
//                          sweep and a shard never run in one folder at the same time;
//   records/.lock-K-of-N   exclusive for shard K of N: a second process of the same shard is
//                          refused at once, other shards run beside it;
//   a shard is also refused while a shard of another count M holds a records/.lock-J-of-M (the
//   two would run some trials twice).
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/io/files.h"

namespace sarnwalk::experiment {

struct Shard {
  int index = 0;  // K, in [0, count)
  int count = 1;  // N, in [1, kMaxShards]
  bool operator==(const Shard&) const = default;
};

inline constexpr int kMaxShards = 100000;

// whether trial `trial` (its index in plan order) belongs to `shard`: trial mod count == index.
bool InShard(std::size_t trial, const Shard& shard);

// "K/N" (decimal, K 0-based) as a shard; throws UserError naming the value and the valid range
// (N in [1, 100000], K in [0, N-1]).
Shard ParseShard(std::string_view text);

// the shard of a Slurm job-array task, from its environment (`get` looks a variable up; nullptr
// if unset): none without SLURM_ARRAY_TASK_ID; else K = (SLURM_ARRAY_TASK_ID -
// SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP and N = SLURM_ARRAY_TASK_COUNT (or, without it,
// (MAX - MIN) / STEP + 1; STEP 1 when unset). Throws UserError naming the variables if they are
// not decimal integers, MIN is missing, or they do not describe a range of tasks (a list such as
// --array=1,4,9, or a resubmitted part of an array: pass --shard K/N then).
std::optional<Shard> ShardFromEnvironment(const std::function<const char*(const char*)>& get =
                                              [](const char* name) {
                                                return static_cast<const char*>(std::getenv(name));
                                              });

// "K/N", as --shard takes it.
std::string ShardText(const Shard& shard);
// the file name of the lock of a shard: ".lock-K-of-N".
std::string ShardLockName(const Shard& shard);

// the locks a sweep holds in `records` (see above) for as long as the returned objects live:
// for no shard the exclusive records/.lock, for a shard the shared records/.lock and its own
// exclusive lock; throws UserError naming the lock file held by another process.
std::vector<std::unique_ptr<io::DirectoryLock>> LockRecords(const std::filesystem::path& records,
                                                            const std::optional<Shard>& shard);

}  // namespace sarnwalk::experiment
