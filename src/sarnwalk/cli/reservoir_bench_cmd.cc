// sarnwalk reservoir-bench: runs one reservoir benchmark (reservoir/benchmarks.h) and prints the
// task error (NRMSE = RMSE / std of the target), the memory capacity where asked, and the
// microseconds per step of the online path (reservoir step + RLS update).
#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/reservoir/benchmarks.h"

namespace sarnwalk::cli {
namespace {

struct ReservoirBenchArgs {
  std::string task = "narma10";
  int units = 30;
  std::uint64_t seed = 1;
  std::string readout = "rls";
  std::string adapt = "none";
  std::string format = "text";
  std::string out;
  ConfigArgs config;
};

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string TaskDescription(const reservoir::BenchmarkParams& p) {
  const std::string split = "washout " + std::to_string(p.washout) + ", train " +
                            std::to_string(p.train) + ", test " + std::to_string(p.test);
  if (p.task == "narma10") return "NARMA-10 (Atiya-Parlos), " + split + ", u ~ U[0, 0.5]";
  if (p.task == "mackey-glass") {
    return "Mackey-Glass tau 17, " + std::to_string(p.mg_horizon) + "-step prediction, " + split;
  }
  return "memory capacity (Jaeger 2001), u ~ U[-0.8, 0.8] i.i.d., " + split;
}

std::string RenderText(const reservoir::BenchmarkParams& p, const reservoir::BenchmarkResult& r) {
  std::ostringstream s;
  s << "task: " << r.task << "  (" << TaskDescription(p) << ")\n";
  s << "reservoir: units " << r.units << ", seed " << r.seed << ", spectral radius of g W_rec "
    << Fixed(r.spectral_radius, 3)
    << (p.reservoir.spectral_radius > 0
            ? " (benchmark default: spectral-radius scaling, not the paper's g^2/sqrt(p_c N) "
              "variance rule)"
            : " (paper's variance rule g^2/sqrt(p_c N))")
    << ", input scaling " << FormatNumber(p.reservoir.input_scaling) << ", bias scale "
    << FormatNumber(p.reservoir.bias_scale) << ", tau " << FormatNumber(p.reservoir.tau_init)
    << " steps\n";
  s << "readout: " << r.readout;
  if (r.readout == "rls") {
    s << " (delta " << FormatNumber(p.rls.delta) << ", lambda " << FormatNumber(p.rls.forgetting)
      << ")";
  } else {
    s << " (regularization " << FormatNumber(p.ridge) << ")";
  }
  s << ", features [r; 1]\n";
  s << "adapt: " << r.adapt;
  if (r.adapt != "none") {
    s << " (" << p.pretrain.epochs << " epochs of " << p.pretrain.window << " steps; IP target "
      << p.pretrain.ip_params.target << "; KL to target " << Fixed(r.pretrain.kl_before, 3)
      << " -> " << Fixed(r.pretrain.kl_after, 3) << " nats";
    if (r.adapt == "ip+tau") {
      s << "; tau by AIS ascent (approximation of SARN): mean tau "
        << Fixed(r.pretrain.tau_mean_before, 2) << " -> " << Fixed(r.pretrain.tau_mean_after, 2)
        << " steps, mean AIS " << Fixed(r.pretrain.ais_before, 3) << " -> "
        << Fixed(r.pretrain.ais_after, 3) << " nats";
    }
    s << ")";
  }
  s << "\n";
  if (r.status != "ok") s << "status: " << r.status << " (" << r.reason << ")\n";
  if (r.has_nrmse)
    s << "nrmse: " << Fixed(r.nrmse, 4) << "  (NRMSE = RMSE / std of the target, test set)\n";
  if (r.has_memory_capacity) {
    const int k = p.mc_max_delay > 0 ? p.mc_max_delay : 2 * r.units;
    s << "memory_capacity: " << Fixed(r.memory_capacity, 3) << "  (sum over delays 1.." << k
      << " of squared correlation, test set; bound N = " << r.units << ")\n";
  }
  s << "us_per_step: " << Fixed(r.us_per_step, 3)
    << "  (microseconds per step of the online path: reservoir step + RLS update)\n";
  return s.str();
}

std::string RenderJson(const reservoir::BenchmarkResult& r) {
  return reservoir::BenchmarkJson(r).dump(2) + "\n";
}

}  // namespace

void AddReservoirBenchCommand(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<ReservoirBenchArgs>();
  CLI::App* sub = app.add_subcommand(
      "reservoir-bench",
      "run a reservoir benchmark (NARMA-10, Mackey-Glass, memory capacity): NRMSE = RMSE / std "
      "of the target, memory capacity, microseconds per online step");
  sub->add_option("--task", args->task, "benchmark task")
      ->check(CLI::IsMember({"narma10", "mackey-glass", "memory-capacity"}))
      ->capture_default_str();
  sub->add_option("--units", args->units, "reservoir neurons N")
      ->transform(DecimalInteger(INT_MIN, INT_MAX))  // the range: the reservoir's params
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "seed of the weights (data seed = seed + 4096)")
      ->transform(DecimalInteger(0, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  sub->add_option("--readout", args->readout, "readout training")
      ->check(CLI::IsMember({"rls", "ridge"}))
      ->capture_default_str();
  sub->add_option("--adapt", args->adapt,
                  "unsupervised pre-training: none, ip (intrinsic plasticity), ip+tau (IP and "
                  "time-constant adaptation, AIS approximation)")
      ->check(CLI::IsMember({"none", "ip", "ip+tau"}))
      ->capture_default_str();
  sub->add_option("--format", args->format, "output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  sub->add_option("--out", args->out, "write the output to this file (default: stdout)");
  AddConfigOptions(sub, args->config);
  sub->callback([sub, args, &ctx]() {
    if (args->units <= 0) {
      throw UserError("--units must be >= 1, got " + std::to_string(args->units));
    }
    reservoir::BenchmarkParams params;
    io::Configure(params, args->config.file, args->config.sets);
    // explicit options win over --config / --set; their defaults equal BenchmarkParams'.
    if (sub->count("--task") > 0) params.task = args->task;
    if (sub->count("--readout") > 0) params.readout = args->readout;
    if (sub->count("--adapt") > 0) params.adapt = args->adapt;
    if (sub->count("--units") > 0) params.reservoir.units = args->units;
    if (sub->count("--seed") > 0) params.reservoir.seed = args->seed;
    if (ShowConfig(args->config, params)) return;
    const reservoir::BenchmarkResult result = reservoir::RunBenchmark(params);
    Emit(args->format == "json" ? RenderJson(result) : RenderText(params, result), args->out);
    ctx.exit_code = result.status == "ok" ? 0 : 1;
  });
}

}  // namespace sarnwalk::cli
