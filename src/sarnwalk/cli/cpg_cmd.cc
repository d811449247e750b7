// `sarnwalk cpg`: the open-loop locomotion network as a time series (no robot attached).
#include <iostream>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/neural/gaits.h"
#include "sarnwalk/neural/trace.h"

namespace sarnwalk::cli {
namespace {

struct CpgConfig {
  neural::LocomotionParams locomotion;
  template <class V>
  void Visit(V& v) {
    v.Section("locomotion", locomotion);
  }
};

// the longest trace: 10 hours of control ticks, a table of about 200 MB
constexpr long kMaxSteps = 1'000'000;

struct CpgArgs {
  std::string gait;
  double mi = -1;          // < 0: not given
  bool mi_given = false;
  long steps = -1;
  std::string direction;
  std::string format = "csv";
  std::string out;
  ConfigArgs config;
};

io::Table TraceTable(const neural::NetworkTrace& trace) {
  io::Table t;
  t.columns = {"step", "time_s", "cpg_o1", "cpg_o2", "pcpg_1", "pcpg_2"};
  for (auto name : kMotorNames) t.columns.emplace_back(name);
  t.rows.reserve(trace.commands.size());
  for (size_t k = 0; k < trace.commands.size(); ++k) {
    const auto& s = trace.signals[k];
    std::vector<double> row = {static_cast<double>(k + 1),
                               static_cast<double>(k + 1) * trace.control_period,
                               s.cpg_o1, s.cpg_o2, s.pcpg_1, s.pcpg_2};
    row.insert(row.end(), trace.commands[k].begin(), trace.commands[k].end());
    t.rows.push_back(std::move(row));
  }
  return t;
}

void RunCpg(const CpgArgs& args) {
  CpgConfig config;
  io::Configure(config, args.config.file, args.config.sets);
  if (args.gait.empty() == !args.mi_given) {
    throw UserError("give exactly one of --gait NAME (" + neural::GaitNames() + ") or --mi VALUE");
  }
  if (!args.gait.empty()) config.locomotion.mi = neural::GaitMi(args.gait);
  if (args.mi_given) {
    if (!(args.mi >= 0.0 && args.mi <= 0.5)) {
      throw UserError("--mi must be in [0, 0.5], got " + FormatNumber(args.mi));
    }
    config.locomotion.mi = args.mi;
  }
  if (!args.direction.empty()) config.locomotion.direction = args.direction;
  if (ShowConfig(args.config, config)) return;
  Validate(config);
  const io::Table table = TraceTable(neural::RecordNetwork(config.locomotion, args.steps));
  Emit(args.format == "json" ? table.ToJson() : table.ToCsv(), args.out);
}

}  // namespace

void AddCpgCommand(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<CpgArgs>();
  CLI::App* sub = app.add_subcommand(
      "cpg", "run the CPG-based locomotion network open loop and write its time series "
             "(step, time_s, cpg_o1, cpg_o2, pcpg_1, pcpg_2, TR0 ... BJ)");
  sub->add_option("--gait", args->gait, "gait by name: " + neural::GaitNames());
  sub->add_option_function<double>(
         "--mi", [args](double v) { args->mi = v, args->mi_given = true; },
         "modulatory input of the CPG, [0, 0.5]")
      ->excludes("--gait");
  sub->add_option("--steps", args->steps, "number of control ticks")
      ->required()
      ->transform(DecimalInteger(0, kMaxSteps));
  sub->add_option("--direction", args->direction,
                  "walking direction: forward, backward, left, right (default: forward)");
  sub->add_option("--format", args->format, "output format")
      ->check(CLI::IsMember({"csv", "json"}))
      ->capture_default_str();
  sub->add_option("--out", args->out, "output file (default: standard output)");
  AddConfigOptions(sub, args->config);
  sub->callback([args, &ctx] {
    RunCpg(*args);
    ctx.exit_code = 0;
  });
}

}  // namespace sarnwalk::cli
