#pragma once
// Runs the real `sarnwalk` binary (path in SARNWALK_BINARY) and captures what it printed.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sarnwalk::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// runs `sarnwalk <args>` through the shell; args are passed verbatim, after the optional shell
// words `prefix` (environment assignments "NAME=value", or "cd DIR &&").
inline CliResult RunCli(const std::string& args, const std::string& prefix = "") {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const std::string cmd = (prefix.empty() ? "" : prefix + " ") + std::string(SARNWALK_BINARY) +
                          " " + args + " >" + (dir / "out").string() + " 2>" +
                          (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = Slurp(dir / "out");
  r.err = Slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace sarnwalk::testing
