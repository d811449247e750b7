#include "sarnwalk/experiment/shard.h"

#include <cerrno>
#include <cstdlib>
#include <regex>

#include "sarnwalk/common/error.h"

namespace sarnwalk::experiment {
namespace {

// a decimal integer in [lo, hi], or nullopt.
std::optional<long long> Decimal(std::string_view text, long long lo, long long hi) {
  if (text.empty() || text.size() > 18 ||
      text.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  const long long v = std::stoll(std::string(text));
  if (v < lo || v > hi) return std::nullopt;
  return v;
}

// the value of a Slurm variable as a decimal integer (nullopt if unset); UserError if it is not
// one.
std::optional<long long> SlurmNumber(const std::function<const char*(const char*)>& get,
                                     const char* name) {
  const char* value = get(name);
  if (value == nullptr) return std::nullopt;
  const auto v = Decimal(value, 0, 1LL << 40);
  if (!v) {
    throw UserError(std::string(name) + " must be a decimal integer, got '" + value + "'");
  }
  return v;
}

}  // namespace

bool InShard(std::size_t trial, const Shard& shard) {
  return trial % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index);
}

Shard ParseShard(std::string_view text) {
  const size_t slash = text.find('/');
  const std::string range = "[1, " + std::to_string(kMaxShards) + "]";
  if (slash == std::string_view::npos) {
    throw UserError("--shard must be K/N (shard K of N, K in [0, N-1], N in " + range + "), got '" +
                    std::string(text) + "'");
  }
  const auto n = Decimal(text.substr(slash + 1), 1, kMaxShards);
  if (!n) {
    throw UserError("--shard '" + std::string(text) + "': the shard count N must be in " + range);
  }
  const auto k = Decimal(text.substr(0, slash), 0, *n - 1);
  if (!k) {
    throw UserError("--shard '" + std::string(text) + "': the shard K must be in [0, " +
                    std::to_string(*n - 1) + "] (0-based)");
  }
  return {static_cast<int>(*k), static_cast<int>(*n)};
}

std::optional<Shard> ShardFromEnvironment(const std::function<const char*(const char*)>& get) {
  const auto id = SlurmNumber(get, "SLURM_ARRAY_TASK_ID");
  if (!id) return std::nullopt;
  const auto min = SlurmNumber(get, "SLURM_ARRAY_TASK_MIN");
  const auto max = SlurmNumber(get, "SLURM_ARRAY_TASK_MAX");
  const auto count = SlurmNumber(get, "SLURM_ARRAY_TASK_COUNT");
  const long long step = SlurmNumber(get, "SLURM_ARRAY_TASK_STEP").value_or(1);
  const std::string seen = "SLURM_ARRAY_TASK_ID=" + std::to_string(*id) +
                           (min ? " SLURM_ARRAY_TASK_MIN=" + std::to_string(*min) : "") +
                           (max ? " SLURM_ARRAY_TASK_MAX=" + std::to_string(*max) : "") +
                           (count ? " SLURM_ARRAY_TASK_COUNT=" + std::to_string(*count) : "") +
                           " step " + std::to_string(step);
  const auto refuse = [&](const std::string& why) {
    return UserError("the Slurm job array (" + seen + ") gives no shard: " + why +
                     "; pass --shard K/N");
  };
  if (!min || (!max && !count)) {
    throw refuse("SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT or _MAX are needed");
  }
  if (step < 1 || *id < *min || (*id - *min) % step != 0)
    throw refuse("the task is not in a range");
  const long long n = count ? *count : (*max - *min) / step + 1;
  if (max && (*max - *min) / step + 1 != n) {
    throw refuse("its tasks are not one range MIN..MAX (a list, or a resubmitted part)");
  }
  const long long k = (*id - *min) / step;
  if (n < 1 || n > kMaxShards || k >= n) {
    throw refuse("shard " + std::to_string(k) + " of " + std::to_string(n) + " is out of range");
  }
  return Shard{static_cast<int>(k), static_cast<int>(n)};
}

std::string ShardText(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

std::string ShardLockName(const Shard& shard) {
  return ".lock-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
}

std::vector<std::unique_ptr<io::DirectoryLock>> LockRecords(const std::filesystem::path& records,
                                                            const std::optional<Shard>& shard) {
  using Lock = io::DirectoryLock;
  std::vector<std::unique_ptr<Lock>> locks;
  if (!shard) {
    locks.push_back(std::make_unique<Lock>(records));
    return locks;
  }
  locks.push_back(std::make_unique<Lock>(records, ".lock", Lock::Mode::kShared));
  locks.push_back(std::make_unique<Lock>(records, ShardLockName(*shard)));
  // the own lock is held first, so of two shards of other counts starting together one at least
  // sees the other's
  static const std::regex kShardLock(R"(\.lock-[0-9]+-of-([0-9]+))");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(records, ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, kShardLock) || m[1] == std::to_string(shard->count)) continue;
    if (io::LockIsHeld(entry.path())) {
      throw UserError("'" + records.string() + "' is being filled by shards of " + m[1].str() +
                      " (one holds '" + name + "'): shard " + ShardText(*shard) +
                      " would run some of their trials again; give every shard of one records "
                      "folder the same count");
    }
  }
  return locks;
}

}  // namespace sarnwalk::experiment
