#include "sarnwalk/reservoir/benchmarks.h"

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/rng.h"
#include "sarnwalk/reservoir/ridge.h"

namespace sarnwalk::reservoir {

ReservoirParams BenchmarkReservoirDefaults() {
  ReservoirParams p;
  p.units = 30;
  p.spectral_radius = 0.9;
  p.connectivity = 0.2;
  p.input_scaling = 0.2;
  p.bias_scale = 0.2;
  p.tau_init = 1.0;
  p.tau_min = 1.0;
  p.tau_max = 20.0;
  return p;
}

RlsParams BenchmarkRlsDefaults() {
  RlsParams p;
  p.delta = 1e-6;
  p.forgetting = 1.0;
  return p;
}

PretrainParams BenchmarkPretrainDefaults() {
  PretrainParams p;
  p.epochs = 20;
  p.window = 1000;
  p.ip_params.target = "gaussian";
  p.ip_params.gauss_mean = 0.0;
  p.ip_params.gauss_sigma = 0.1;
  return p;
}

bool Narma10(const Eigen::VectorXd& u, Eigen::VectorXd& y) {
  const Eigen::Index n = u.size();
  y.setZero(n + 1);
  for (Eigen::Index t = 9; t < n; ++t) {
    double sum = 0.0;
    for (int i = 0; i < 10; ++i) sum += y(t - i);
    y(t + 1) = 0.3 * y(t) + 0.05 * y(t) * sum + 1.5 * u(t - 9) * u(t) + 0.1;
    if (!std::isfinite(y(t + 1)) || std::abs(y(t + 1)) > 1e3) return false;
  }
  return true;
}

Eigen::VectorXd MackeyGlass(int samples, double x0) {
  constexpr double kH = 0.1, kBeta = 0.2, kGamma = 0.1, kPow = 10.0;
  constexpr int kDelay = 170, kPerSample = 10, kTransient = 1000;  // steps of h, samples
  const int total_steps = (kTransient + samples) * kPerSample;
  std::vector<double> x(kDelay + 1 + total_steps, x0);  // x[kDelay] is time 0
  auto f = [](double xt, double xd) {
    return kBeta * xd / (1.0 + std::pow(xd, kPow)) - kGamma * xt;
  };
  for (int s = 0; s < total_steps; ++s) {
    const int i = kDelay + s;
    const double xd0 = x[i - kDelay], xd1 = x[i - kDelay + 1], xdm = 0.5 * (xd0 + xd1);
    const double k1 = f(x[i], xd0);
    const double k2 = f(x[i] + 0.5 * kH * k1, xdm);
    const double k3 = f(x[i] + 0.5 * kH * k2, xdm);
    const double k4 = f(x[i] + kH * k3, xd1);
    x[i + 1] = x[i] + kH / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  Eigen::VectorXd out(samples);
  for (int k = 0; k < samples; ++k) out(k) = x[kDelay + (kTransient + k) * kPerSample];
  return out;
}

BenchmarkData MakeBenchmarkData(const BenchmarkParams& p, std::uint64_t data_seed) {
  const int total = p.washout + p.train + p.test;
  BenchmarkData d;
  Rng rng(data_seed);
  if (p.task == "narma10") {
    Eigen::VectorXd ny;
    for (int attempt = 0;; ++attempt) {
      d.u.resize(total);
      for (int t = 0; t < total; ++t) d.u(t) = rng.Uniform(0.0, 0.5);
      if (Narma10(d.u, ny)) break;
      if (attempt > 100) throw UserError("NARMA-10 series diverged for 100 draws");
    }
    d.y = ny.tail(total);  // y(t+1) for step t
  } else if (p.task == "mackey-glass") {
    const Eigen::VectorXd x = MackeyGlass(total + p.mg_horizon, 1.2 + 0.1 * rng.Uniform(-1.0, 1.0));
    d.u = x.head(total).array() - 1.0;
    d.y = x.segment(p.mg_horizon, total).array() - 1.0;
  } else {  // memory-capacity
    const int kmax = p.mc_max_delay > 0 ? p.mc_max_delay : 2 * p.reservoir.units;
    if (kmax > p.washout) {
      throw UserError("memory-capacity needs washout >= the largest delay (" +
                      std::to_string(kmax) + "), got washout = " + std::to_string(p.washout));
    }
    d.u.resize(total);
    for (int t = 0; t < total; ++t) d.u(t) = rng.Uniform(-0.8, 0.8);
    d.y.setZero(total, kmax);
    for (int t = 0; t < total; ++t) {
      for (int k = 1; k <= kmax && k <= t; ++k) d.y(t, k - 1) = d.u(t - k);
    }
  }
  return d;
}

namespace {

double Correlation2(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double n = static_cast<double>(a.size());
  const double ma = a.mean(), mb = b.mean();
  const double caa = (a.array() - ma).square().sum(), cbb = (b.array() - mb).square().sum();
  const double cab = ((a.array() - ma) * (b.array() - mb)).sum();
  (void)n;
  if (!(caa > 0.0) || !(cbb > 0.0)) return 0.0;
  return cab * cab / (caa * cbb);
}

// times reservoir Step + features + RLS update over the training steps; returns us per step.
double TimeOnlinePath(const BenchmarkParams& p, Reservoir& res, const BenchmarkData& d,
                      RlsReadout& rls, Eigen::VectorXd& f) {
  const int n = res.units();
  res.Reset();
  for (int t = 0; t < p.washout; ++t) res.Step(d.u(t));
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = p.washout; t < p.washout + p.train; ++t) {
    f.head(n) = res.Step(d.u(t));
    rls.Update(f, d.y.row(t).transpose());
  }
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(t1 - t0).count() / p.train;
}

}  // namespace

BenchmarkResult RunBenchmark(const BenchmarkParams& params) {
  BenchmarkParams p = params;
  Validate(p);
  CheckReservoirParams(p.reservoir, "reservoir.");
  if (p.reservoir.inputs != 1) {
    throw UserError(
        "benchmarks drive the reservoir with 1 input; reservoir.inputs must be 1, got " +
        std::to_string(p.reservoir.inputs));
  }
  BenchmarkResult result;
  result.task = p.task;
  result.units = p.reservoir.units;
  result.seed = p.reservoir.seed;
  result.readout = p.readout;
  result.adapt = p.adapt;

  const BenchmarkData d = MakeBenchmarkData(p, BenchmarkDataSeed(p));
  Reservoir res(p.reservoir);
  result.spectral_radius = res.EffectiveSpectralRadius();
  if (p.adapt != "none") {
    PretrainParams pp = p.pretrain;
    pp.ip = true;
    pp.timescale = p.adapt == "ip+tau";
    result.pretrain = Pretrain(pp, d.u.head(p.washout + p.train), res);
  }
  const int n = res.units(), m = static_cast<int>(d.y.cols());
  Eigen::VectorXd f(n + 1);
  f(n) = 1.0;

  Eigen::MatrixXd w;
  if (p.readout == "rls") {
    RlsReadout rls(n + 1, m, p.rls);
    result.us_per_step = TimeOnlinePath(p, res, d, rls, f);
    if (rls.diverged()) {
      result.status = "diverged";
      result.reason = rls.reason();
      return result;
    }
    w = rls.weights();
  } else {
    RidgeAccumulator acc(n + 1, m);
    res.Reset();
    for (int t = 0; t < p.washout + p.train; ++t) {
      f.head(n) = res.Step(d.u(t));
      if (t >= p.washout) acc.Add(f, d.y.row(t).transpose());
    }
    w = acc.Solve(p.ridge);
    RlsReadout rls(n + 1, m, p.rls);
    result.us_per_step = TimeOnlinePath(p, res, d, rls, f);
  }

  // test: continue from the state after training
  Eigen::MatrixXd pred(p.test, m), truth(p.test, m);
  Eigen::VectorXd z(m);
  for (int t = 0; t < p.test; ++t) {
    const int s = p.washout + p.train + t;
    f.head(n) = res.Step(d.u(s));
    z.noalias() = w.transpose() * f;
    pred.row(t) = z.transpose();
    truth.row(t) = d.y.row(s);
  }
  if (p.task == "memory-capacity") {
    double mc = 0.0;
    for (int k = 0; k < m; ++k) mc += Correlation2(pred.col(k), truth.col(k));
    result.has_memory_capacity = true;
    result.memory_capacity = mc;
  } else {
    double sum = 0.0;
    for (int k = 0; k < m; ++k) {
      const Eigen::VectorXd yt = truth.col(k);
      const double sd = std::sqrt((yt.array() - yt.mean()).square().mean());
      const double rmse = std::sqrt((pred.col(k) - yt).array().square().mean());
      sum += sd > 0.0 ? rmse / sd : rmse;
    }
    result.has_nrmse = true;
    result.nrmse = sum / m;
  }
  if (!std::isfinite(result.nrmse) || !std::isfinite(result.memory_capacity)) {
    result.status = "diverged";
    result.reason = "non-finite test prediction";
  }
  return result;
}

nlohmann::json BenchmarkJson(const BenchmarkResult& r) {
  nlohmann::json j;
  j["task"] = r.task;
  j["units"] = r.units;
  j["seed"] = r.seed;
  if (r.has_nrmse && std::isfinite(r.nrmse)) j["nrmse"] = r.nrmse;
  if (r.has_memory_capacity && std::isfinite(r.memory_capacity)) {
    j["memory_capacity"] = r.memory_capacity;
  }
  j["us_per_step"] = r.us_per_step;
  j["readout"] = r.readout;
  j["adapt"] = r.adapt;
  j["status"] = r.status;
  if (r.status != "ok") j["reason"] = r.reason;
  return j;
}

}  // namespace sarnwalk::reservoir
