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

// reads a whole file; throws UserError naming the path if it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

// a file of the source tree (models/amos2.xml, tools/...): `path` itself if it exists, else, for a
// relative path, the same path below the parent of the executable's folder (a build folder inside
// the source tree). `tried` (optional) gets the second place looked at. Empty if neither exists.
std::filesystem::path FindProjectFile(const std::filesystem::path& path,
                                      std::filesystem::path* tried = nullptr);

// a table of numbers with named columns, rendered as CSV (header line, %.9g values).
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // rows x columns

  std::string ToCsv() const;
  // {"columns": [...], "rows": [[...], ...]}
  std::string ToJson() const;
};

}  // namespace sarnwalk::io
