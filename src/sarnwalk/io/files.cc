#include "sarnwalk/io/files.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "sarnwalk/common/error.h"

namespace sarnwalk::io {

void WriteFileAtomic(const std::filesystem::path& path, std::string_view content) {
  std::error_code ec;
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) {
      throw UserError("cannot create directory '" + path.parent_path().string() +
                      "': " + ec.message());
    }
  }
  const std::filesystem::path tmp =
      path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw UserError("cannot write '" + path.string() + "'");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      throw UserError("writing '" + path.string() + "' failed");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw UserError("cannot move output into place at '" + path.string() + "'");
  }
}

void RequireWritableDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw UserError("cannot create the output folder '" + dir.string() +
                    "': " + (ec ? ec.message() : std::string("not a folder")));
  }
  const std::filesystem::path probe = dir / (".write-probe." + std::to_string(::getpid()));
  {
    std::ofstream out(probe, std::ios::binary);
    out << "probe";
    if (!out) throw UserError("cannot write in the output folder '" + dir.string() + "'");
  }
  std::filesystem::remove(probe, ec);
}

void RequireCreatableDirectory(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  if (ec) throw UserError("output folder '" + dir.string() + "': " + ec.message());
  while (!fs::exists(existing, ec) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) {
    throw UserError("cannot create the output folder '" + dir.string() + "': '" +
                    existing.string() + "' is not a folder");
  }
  if (::access(existing.c_str(), W_OK) != 0) {
    throw UserError("cannot create the output folder '" + dir.string() + "': '" +
                    existing.string() + "' is not writable");
  }
}

DirectoryLock::DirectoryLock(const std::filesystem::path& dir, const std::string& name, Mode mode)
    : dir_(dir) {
  const std::filesystem::path lock = dir / name;
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw UserError("cannot create the lock file '" + lock.string() + "'");
  const int how = mode == Mode::kExclusive ? LOCK_EX : LOCK_SH;
  if (::flock(fd_, how | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw UserError("'" + dir.string() + "' is in use by another sarnwalk (it holds '" +
                    lock.string() + "'); wait for it, or use another output folder");
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

int DirectoryLock::RemoveStaleTemporaries(
    const std::function<bool(const std::string&)>& owned) const {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t tmp = name.find(".tmp.");
    if (!entry.is_regular_file(ec) || tmp == std::string::npos) continue;
    if (owned && !owned(name.substr(0, tmp))) continue;
    removed += std::filesystem::remove(entry.path(), ec) ? 1 : 0;
  }
  return removed;
}

bool LockIsHeld(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDWR | O_CLOEXEC);  // NFS: an exclusive flock needs write
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases the lock if it was had
  return held;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError("cannot read file '" + path.string() + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

namespace {

// `relative` where sarnwalk's own files are: below the parent of the executable's folder (a build
// folder in the source tree) if it is there, else below <that parent>/share/sarnwalk (an installed
// sarnwalk, `cmake --install`); empty if it is in neither or the path is not relative.
std::filesystem::path BesideExecutable(const std::filesystem::path& relative) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || !relative.is_relative()) return {};
  const std::filesystem::path root = exe.parent_path().parent_path();
  if (std::filesystem::exists(root / relative, ec)) return root / relative;
  const std::filesystem::path installed = root / "share" / "sarnwalk" / relative;
  return std::filesystem::exists(installed, ec) ? installed : root / relative;
}

}  // namespace

std::filesystem::path FindProjectFile(const std::filesystem::path& path,
                                      std::filesystem::path* tried) {
  namespace fs = std::filesystem;
  if (fs::exists(path)) return path;
  const fs::path candidate = BesideExecutable(path);
  if (candidate.empty()) return {};
  if (tried != nullptr) *tried = candidate;
  return fs::exists(candidate) ? candidate : fs::path();
}

std::filesystem::path FindShippedFile(const std::filesystem::path& relative) {
  const std::filesystem::path candidate = BesideExecutable(relative);
  return !candidate.empty() && std::filesystem::is_regular_file(candidate)
             ? candidate
             : std::filesystem::path();
}

int RunProgramQuietly(const std::vector<std::string>& argv) { return RunProgram(argv, ""); }

int RunProgram(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  if (argv.empty()) return -1;
  const std::string out = log.empty() ? std::string("/dev/null") : log.string();
  const int mode = log.empty() ? O_WRONLY : O_WRONLY | O_CREAT | O_APPEND;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), mode, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Table::ToCsv() const {
  std::string out;
  for (size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i];
  out += "\n";
  char buf[32];
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.9g", row[i]);
      if (i) out += ",";
      out += buf;
    }
    out += "\n";
  }
  return out;
}

std::string Table::ToJson() const {
  nlohmann::json j;
  j["columns"] = columns;
  nlohmann::json rows_json = nlohmann::json::array();
  for (const auto& row : rows) {
    nlohmann::json r = nlohmann::json::array();
    for (double v : row) {
      if (std::isfinite(v)) {
        r.push_back(v);
      } else {
        r.push_back(nullptr);
      }
    }
    rows_json.push_back(std::move(r));
  }
  j["rows"] = std::move(rows_json);
  return j.dump() + "\n";
}

}  // namespace sarnwalk::io
