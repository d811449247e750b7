#pragma once
// The `sarnwalk` subcommands. Each lives in its own <name>_cmd.cc, parses its options, calls one
// library function that returns a result struct, and prints or writes it (STYLE.md item 10).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace sarnwalk::cli {

// what a subcommand's callback reports back to main(): the process exit code.
struct Context {
  int exit_code = 0;
};

// options shared by commands that take a configuration: --config FILE and --set key=value.
struct ConfigArgs {
  std::string file;                // TOML config file ("" = built-in defaults)
  std::vector<std::string> sets;   // "section.key=value" overrides, applied in order
};
void AddConfigOptions(CLI::App* sub, ConfigArgs& args);

// prints `text` to stdout, or writes it atomically to `out` (and says where on stderr).
void Emit(const std::string& text, const std::string& out);

void AddCpgCommand(CLI::App& app, Context& ctx);
void AddCoursesCommand(CLI::App& app, Context& ctx);
void AddRunCommand(CLI::App& app, Context& ctx);
void AddReservoirBenchCommand(CLI::App& app, Context& ctx);
void AddTrainCommand(CLI::App& app, Context& ctx);
void AddExperimentCommand(CLI::App& app, Context& ctx);

}  // namespace sarnwalk::cli
