#pragma once
// Output files: written whole or not at all (a temporary file renamed into place), so a failed run
// never leaves a half-written result behind.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace sarnwalk::io {

// writes `content` to `path` atomically (same-directory temporary + rename); creates parent
// directories; throws UserError if the location cannot be written.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

// creates the folder `dir` if needed and checks that a file can be written in it (a probe file,
// written and removed); throws UserError naming the folder and the reason if not. For checking an
// output folder before any work starts.
void RequireWritableDirectory(const std::filesystem::path& dir);

// checks, writing nothing, that the folder `dir` exists and is writable or can be created: its
// nearest existing ancestor must be a writable folder. Throws UserError naming the path and the
// reason if not. For refusing an output folder before any input is acted on.
void RequireCreatableDirectory(const std::filesystem::path& dir);

// a lock on the folder `dir` (flock on the file dir/`name`, created if needed), held until the
// object is destroyed; throws UserError at once, naming the lock file, if another process (or
// another lock object) holds it in a way that excludes this one: an exclusive lock excludes every
// other lock on the file, a shared one only exclusive ones. While the default exclusive lock on
// dir/.lock is held, no other sarnwalk writes in `dir`, so temporary files there ("*.tmp.<pid>",
// left by a killed run) are stale: RemoveStaleTemporaries deletes them. (On a network file system
// flock must reach the server: NFS does so; Lustre needs the mount option "flock".)
class DirectoryLock {
 public:
  enum class Mode { kExclusive, kShared };
  explicit DirectoryLock(const std::filesystem::path& dir, const std::string& name = ".lock",
                         Mode mode = Mode::kExclusive);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  // deletes the temporary files WriteFileAtomic leaves when killed, of every file (`owned` empty)
  // or of the files whose names `owned` accepts (the name before ".tmp."); returns how many.
  int RemoveStaleTemporaries(const std::function<bool(const std::string&)>& owned = {}) const;

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
};

// whether some process holds a lock on the lock file `file` (an exclusive lock is tried without
// waiting, and released at once if it was had); false if the file does not exist.
bool LockIsHeld(const std::filesystem::path& file);

// reads a whole file; throws UserError naming the path if it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

// a file of the source tree (models/amos2.xml, tools/...): `path` itself if it exists, else, for a
// relative path, the same path below the parent of the executable's folder (a build folder inside
// the source tree) or below its share/sarnwalk (an installed sarnwalk). `tried` (optional) gets the
// place looked at last. Empty if none exists.
std::filesystem::path FindProjectFile(const std::filesystem::path& path,
                                      std::filesystem::path* tried = nullptr);

// a file that comes with sarnwalk and is run by it (tools/*.py): `relative` below the parent of the
// executable's folder or its share/sarnwalk only, never in the working directory (a script there
// is not ours to run). Empty if it is not there.
std::filesystem::path FindShippedFile(const std::filesystem::path& relative);

// runs the program argv[0] (looked up on PATH if it has no '/') with the arguments argv[1..]
// directly, without a shell, so no argument is ever interpreted (quotes, ';', '$' are just
// characters); standard input from /dev/null, its output discarded; waits for it. Returns its exit
// code, or -1 if it could not be started or was ended by a signal.
int RunProgramQuietly(const std::vector<std::string>& argv);
// the same with its standard output and error appended to the file `log` (created if missing).
int RunProgram(const std::vector<std::string>& argv, const std::filesystem::path& log);

// a table of numbers with named columns, rendered as CSV (header line, %.9g values).
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // rows x columns

  std::string ToCsv() const;
  // {"columns": [...], "rows": [[...], ...]}
  std::string ToJson() const;
};

}  // namespace sarnwalk::io
