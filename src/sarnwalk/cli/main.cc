// sarnwalk: the command line. Thin: each subcommand parses, calls one library function, prints.
#include <cerrno>
#include <cstdlib>
#include <iostream>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/mujoco_version.h"
#include "sarnwalk/version.h"

namespace sarnwalk::cli {

void AddConfigOptions(CLI::App* sub, ConfigArgs& args) {
  sub->add_option("--config", args.file, "TOML config file (default: built-in defaults)");
  sub->add_option("--set", args.sets,
                  "override one parameter: section.key=value (repeatable; after --config and the "
                  "options)")
      ->allow_extra_args(false)
      ->take_all();
  sub->add_flag("--show-config", args.show,
                "print every parameter (after --config and --set) as TOML and stop");
}

CLI::Option* Shorthand(ConfigArgs& args, CLI::Option* option, const std::string& key) {
  args.shorthands.emplace_back(option, key);
  return option;
}

std::vector<std::string> EffectiveSets(const ConfigArgs& args) {
  std::vector<std::string> sets;
  for (const auto& [option, key] : args.shorthands) {
    if (option->count() > 0) sets.push_back(key + "=" + option->as<std::string>());
  }
  sets.insert(sets.end(), args.sets.begin(), args.sets.end());
  return sets;
}

CLI::Validator DecimalInteger(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& value) -> std::string {
        const std::string got = value;
        size_t i = (!value.empty() && (value[0] == '+' || value[0] == '-')) ? 1 : 0;
        const bool digits = i < value.size() && value.find_first_not_of("0123456789", i) ==
                                                    std::string::npos;
        if (!digits) return "expects a decimal integer in " + range + ", got '" + got + "'";
        while (i + 1 < value.size() && value[i] == '0') value.erase(i, 1);
        errno = 0;
        const long long v = std::strtoll(value.c_str(), nullptr, 10);
        if (errno == ERANGE || v < lo || v > hi) {
          return "must be in " + range + ", got '" + got + "'";
        }
        return "";
      },
      "INT in " + range);
}

void Emit(const std::string& text, const std::string& out) {
  if (out.empty() || out == "-") {
    std::cout << text << std::flush;
  } else {
    io::WriteFileAtomic(out, text);
    std::cerr << "wrote " << out << "\n";
  }
}

namespace {

std::string ListSubcommands(const CLI::App& app) {
  std::string s;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    s += (s.empty() ? "" : ", ") + sub->get_name();
  }
  return s;
}

std::string ListOptions(const CLI::App& app) {
  std::string s;
  for (const auto* opt : app.get_options()) {
    if (opt->get_lnames().empty()) continue;
    s += (s.empty() ? "" : ", ") + std::string("--") + opt->get_lnames().front();
  }
  return s;
}

}  // namespace
}  // namespace sarnwalk::cli

int main(int argc, char** argv) {
  using namespace sarnwalk;
  CLI::App app{"sarnwalk: AMOS II hexapod with CPG control and self-adaptive reservoir forward "
               "models (Dasgupta et al. 2015)",
               "sarnwalk"};
  try {
    sim::RequireMatchingMujoco();
  } catch (const UserError& e) {
    std::cerr << "sarnwalk: " << e.what() << "\n";
    return cli::kExitInternal;
  }
  app.set_version_flag("--version", std::string("sarnwalk ") + kVersion + " (commit " + kCommit +
                                        ", MuJoCo " + sim::MujocoVersion() + ")");
  app.require_subcommand(1);
  cli::Context ctx;
  cli::AddCpgCommand(app, ctx);
  cli::AddCoursesCommand(app, ctx);
  cli::AddRunCommand(app, ctx);
  cli::AddReservoirBenchCommand(app, ctx);
  cli::AddTrainCommand(app, ctx);
  cli::AddExperimentCommand(app, ctx);
  cli::AddConvertModelCommand(app, ctx);
  cli::AddReproduceCommand(app, ctx);

  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->check_name(argv[1]);
    }
    if (!known) {
      std::cerr << "sarnwalk: unknown subcommand '" << argv[1]
                << "'; valid subcommands: " << cli::ListSubcommands(app) << "\n";
      return cli::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sarnwalk: " << e.what() << "\n";
    const CLI::App* where = &app;
    for (const auto* sub : app.get_subcommands()) where = sub;
    if (where == &app) {
      std::cerr << "valid subcommands: " << cli::ListSubcommands(app) << "\n";
    } else {
      std::cerr << "valid options of '" << where->get_name() << "': " << cli::ListOptions(*where)
                << "\n";
    }
    std::cerr << "run 'sarnwalk" << (where == &app ? "" : " " + where->get_name())
              << " --help' for details\n";
    return cli::kExitBadInput;
  } catch (const UserError& e) {
    std::cerr << "sarnwalk: " << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "sarnwalk: internal error: " << e.what() << "\n";
    return cli::kExitInternal;
  }
  return ctx.exit_code;
}
