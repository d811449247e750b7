#pragma once
// Output files: written whole or not at all (a temporary file renamed into place), so a failed run
// never leaves a half-written result behind.
#include <filesystem>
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

// an exclusive lock on the folder `dir` (flock on dir/.lock, created if needed), held until the
// object is destroyed; throws UserError at once if another process (or another lock object)
// holds it. While it is held, no other sarnwalk writes in `dir`, so temporary files there
// ("*.tmp.<pid>", left by a killed run) are stale: RemoveStaleTemporaries deletes them.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::filesystem::path& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  // deletes the temporary files WriteFileAtomic leaves when killed; returns how many.
  int RemoveStaleTemporaries() const;

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
};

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
