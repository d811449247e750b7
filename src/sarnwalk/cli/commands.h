#pragma once
// The `sarnwalk` subcommands. Each lives in its own <name>_cmd.cc, parses its options, calls one
// library function that returns a result struct, and prints or writes it (a thin command line,
// docs/style.md).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "sarnwalk/io/config.h"

namespace sarnwalk::cli {

// exit codes of sarnwalk:
//   0 done (a trial that fell or timed out is a result, not a failure)
//   1 internal error, or a MuJoCo library other than the one sarnwalk was built against
//   2 bad input (unknown name, value out of range, unreadable file, unwritable output), nothing
//     written
//   3 the simulation became unstable (run), or some trial of an experiment ended with status
//     "unstable" or "error" (each is listed on standard error; the tables are still written)
//   4 experiment --aggregate: some trial has no record made with the same parameters (each is
//     listed on standard error), no table written
inline constexpr int kExitDone = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitUnstable = 3;
inline constexpr int kExitIncomplete = 4;

// what a subcommand's callback reports back to main(): the process exit code.
struct Context {
  int exit_code = kExitDone;
};

// options shared by commands that take a configuration: --config FILE and --set key=value.
// Precedence, lowest first: the built-in defaults, --config, the command's own options that stand
// for a parameter (e.g. `run --seed 7` for seed=7; only when given), --set in the order given.
struct ConfigArgs {
  std::string file;               // TOML config file ("" = built-in defaults)
  std::vector<std::string> sets;  // "section.key=value" overrides, applied in order
  bool show = false;              // print the effective configuration and stop
  // the options that stand for a parameter key, with that key
  std::vector<std::pair<const CLI::Option*, std::string>> shorthands;
};
void AddConfigOptions(CLI::App* sub, ConfigArgs& args);
// registers `option` as standing for the parameter `key`; returns it.
CLI::Option* Shorthand(ConfigArgs& args, CLI::Option* option, const std::string& key);
// "key=value" for each shorthand option that was given, then the --set overrides.
std::vector<std::string> EffectiveSets(const ConfigArgs& args);

// an integer option's value must be written in decimal digits, with an optional sign, and lie in
// [lo, hi]; leading zeros are dropped ("010" is 10, not CLI11's octal 8; "0x10" and "1e3" are
// refused). Use as option->transform(DecimalInteger(lo, hi)).
CLI::Validator DecimalInteger(long long lo, long long hi);

// prints `text` to stdout, or writes it atomically to `out` (and says where on stderr).
void Emit(const std::string& text, const std::string& out);

// with --show-config: prints the parameters (after --config and --set) as TOML, with units, ranges
// and docs in comments, and returns true (the command then stops); a file to edit and pass back.
template <class T>
bool ShowConfig(const ConfigArgs& args, T& params) {
  if (args.show) Emit(io::ToToml(Flatten(params)), "");
  return args.show;
}

void AddCpgCommand(CLI::App& app, Context& ctx);
void AddCoursesCommand(CLI::App& app, Context& ctx);
void AddRunCommand(CLI::App& app, Context& ctx);
void AddReservoirBenchCommand(CLI::App& app, Context& ctx);
void AddTrainCommand(CLI::App& app, Context& ctx);
void AddExperimentCommand(CLI::App& app, Context& ctx);
void AddConvertModelCommand(CLI::App& app, Context& ctx);
void AddReproduceCommand(CLI::App& app, Context& ctx);
void AddReproduceCommand(CLI::App& app, Context& ctx);

}  // namespace sarnwalk::cli
