// Running sarnwalk's own programs: no shell between us and them, never a script from the working
// directory.
#include "sarnwalk/io/files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace sarnwalk::io {
namespace {

TEST(Files, ProgramsRunWithoutAShellSoNoArgumentIsInterpreted) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sarnwalk_spawn_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // through a shell this would also touch "injected" in the working directory
  const std::string odd = (dir / "a'; touch injected; echo '").string();
  EXPECT_EQ(RunProgramQuietly({"touch", odd}), 0);
  EXPECT_TRUE(std::filesystem::exists(odd));  // one file with that whole name
  EXPECT_FALSE(std::filesystem::exists("injected"));
  EXPECT_EQ(RunProgramQuietly({"/bin/sh", "-c", "exit 3"}), 3);
  EXPECT_EQ(RunProgramQuietly({"/nonexistent/program"}), -1);
  EXPECT_EQ(RunProgramQuietly({}), -1);
  std::filesystem::remove_all(dir);
}

TEST(Files, ShippedFilesAreNeverTakenFromTheWorkingDirectory) {
  // tools/plot_experiment.py is found beside the build folder whatever the working directory
  const auto shipped = FindShippedFile("tools/plot_experiment.py");
  ASSERT_FALSE(shipped.empty());
  EXPECT_TRUE(std::filesystem::exists(shipped));
  const auto cwd = std::filesystem::current_path();
  const auto dir =
      std::filesystem::temp_directory_path() / ("sarnwalk_cwd_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "tools");
  WriteFileAtomic(dir / "tools" / "not_shipped.py", "print('not ours')\n");
  std::filesystem::current_path(dir);
  EXPECT_EQ(FindShippedFile("tools/plot_experiment.py"), shipped);
  EXPECT_TRUE(FindShippedFile("tools/not_shipped.py").empty());
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sarnwalk::io
