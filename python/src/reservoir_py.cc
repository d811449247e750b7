// sarnwalk._core.Sarn: a SARN reservoir (reservoir/reservoir.h) with a linear readout of the
// features f = [r; 1] (or r), fitted by ridge regression (reservoir/ridge.h, the accumulated form
// the benchmarks use) or online by RLS (reservoir/rls.h); the benchmarks and their data
// (reservoir/benchmarks.h).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <optional>

#include "bindings.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/reservoir/benchmarks.h"
#include "sarnwalk/reservoir/pretraining.h"
#include "sarnwalk/reservoir/ridge.h"
#include "sarnwalk/reservoir/sarn.h"

namespace sarnwalk::python {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using reservoir::BenchmarkParams;

// the parameters of a Sarn: the forward model's defaults (reservoir.h) or, with `benchmark`, the
// benchmarks' (benchmarks.h), then the assignments.
reservoir::SarnParams SarnParamsFrom(const std::vector<std::string>& sets, bool benchmark) {
  reservoir::SarnParams p;
  if (benchmark) {
    p.reservoir = reservoir::BenchmarkReservoirDefaults();
    p.rls = reservoir::BenchmarkRlsDefaults();
  }
  io::Configure(p, {}, sets);
  return p;
}

class Sarn {
 public:
  Sarn(const std::vector<std::string>& sets, bool benchmark, bool bias)
      : params_(SarnParamsFrom(sets, benchmark)),
        benchmark_(benchmark),
        res_(params_.reservoir),
        bias_(bias),
        f_(res_.units() + (bias ? 1 : 0)) {
    if (bias_) f_(res_.units()) = 1.0;
  }

  // one step with input u (K); the rates r(t+1) (N).
  VectorXd Step(const VectorXd& u) {
    CheckInput(u.size());
    return res_.Step(u);
  }
  // the rates after each row of `u` (T x K) -> T x N.
  MatrixXd States(const MatrixXd& u) {
    CheckInput(u.cols());
    MatrixXd r(u.rows(), res_.units());
    for (Eigen::Index t = 0; t < u.rows(); ++t) r.row(t) = res_.Step(u.row(t).transpose());
    return r;
  }
  // ridge regression of y (T x M) on the features after each row of u, rows from `warmup` on.
  void Fit(const MatrixXd& u, const MatrixXd& y, int warmup, double ridge) {
    CheckSeries(u, y, warmup);
    reservoir::RidgeAccumulator acc(static_cast<int>(f_.size()), static_cast<int>(y.cols()));
    for (Eigen::Index t = 0; t < u.rows(); ++t) {
      Features(u.row(t).transpose());
      if (t >= warmup) acc.Add(f_, y.row(t).transpose());
    }
    w_ = acc.Solve(ridge);
    rls_.reset();
  }
  // RLS on y, rows from `warmup` on, continuing an earlier Train; the a-priori predictions
  // W(t-1)^T f(t) of every row (T x M; rows before `warmup`: the readout's prediction then).
  MatrixXd Train(const MatrixXd& u, const MatrixXd& y, int warmup) {
    CheckSeries(u, y, warmup);
    if (!rls_ || rls_->outputs() != y.cols()) {
      rls_.emplace(static_cast<int>(f_.size()), static_cast<int>(y.cols()), params_.rls);
    }
    MatrixXd z(u.rows(), y.cols());
    for (Eigen::Index t = 0; t < u.rows(); ++t) {
      Features(u.row(t).transpose());
      if (t >= warmup) {
        z.row(t) = (rls_->Update(f_, y.row(t).transpose()) + y.row(t).transpose()).transpose();
      } else {
        z.row(t) = rls_->Predict(f_).transpose();
      }
    }
    w_ = rls_->weights();
    if (rls_->diverged()) throw UserError(std::string("RLS diverged: ") + rls_->reason());
    return z;
  }
  // the readout's prediction after each row of u (T x M).
  MatrixXd Run(const MatrixXd& u) {
    if (w_.size() == 0) throw UserError("the readout is not trained: call fit or train first");
    CheckInput(u.cols());
    MatrixXd z(u.rows(), w_.cols());
    for (Eigen::Index t = 0; t < u.rows(); ++t) {
      Features(u.row(t).transpose());
      z.row(t) = (w_.transpose() * f_).transpose();
    }
    return z;
  }
  // pre-training (pretraining.h) on u (T x K) with the assignments over the defaults (the
  // benchmarks' if this reservoir has theirs); leaves the reservoir reset.
  nb::dict Pretrain(const MatrixXd& u, const std::vector<std::string>& sets) {
    reservoir::PretrainParams p =
        benchmark_ ? reservoir::BenchmarkPretrainDefaults() : reservoir::PretrainParams{};
    io::Configure(p, {}, sets);
    const reservoir::PretrainReport r = reservoir::Pretrain(p, u, res_);
    nb::dict d;
    d["kl_before"] = r.kl_before;
    d["kl_after"] = r.kl_after;
    d["ais_before"] = r.ais_before;
    d["ais_after"] = r.ais_after;
    d["tau_mean_before"] = r.tau_mean_before;
    d["tau_mean_after"] = r.tau_mean_after;
    return d;
  }
  void Reset() { res_.Reset(); }
  void ResetReadout() {
    w_.resize(0, 0);
    rls_.reset();
  }

  const reservoir::Reservoir& res() const { return res_; }
  const MatrixXd& w_out() const { return w_; }
  void set_w_out(const MatrixXd& w) {
    if (w.rows() != f_.size()) {
      throw UserError("w_out must have " + std::to_string(f_.size()) + " rows (features), got " +
                      std::to_string(w.rows()));
    }
    w_ = w;
    rls_.reset();
  }
  int features() const { return static_cast<int>(f_.size()); }
  bool bias() const { return bias_; }
  nb::list params() { return FieldsOf(params_); }

 private:
  void Features(const VectorXd& u) { f_.head(res_.units()) = res_.Step(u); }
  void CheckInput(Eigen::Index k) const {
    if (k != res_.inputs()) {
      throw UserError("the input must have " + std::to_string(res_.inputs()) +
                      " columns (reservoir.inputs), got " + std::to_string(k));
    }
  }
  void CheckSeries(const MatrixXd& u, const MatrixXd& y, int warmup) const {
    CheckInput(u.cols());
    if (u.rows() != y.rows()) {
      throw UserError("input and target must have the same number of rows, got " +
                      std::to_string(u.rows()) + " and " + std::to_string(y.rows()));
    }
    if (warmup < 0 || warmup >= u.rows()) {
      throw UserError("warmup must be in [0, " + std::to_string(u.rows() - 1) + "], got " +
                      std::to_string(warmup));
    }
  }

  reservoir::SarnParams params_;
  bool benchmark_;
  reservoir::Reservoir res_;
  bool bias_;
  VectorXd f_;  // features [r; 1] or r
  MatrixXd w_;  // readout (features x M), empty until trained
  std::optional<reservoir::RlsReadout> rls_;
};

BenchmarkParams BenchmarkFrom(const std::vector<std::string>& sets) {
  BenchmarkParams p;
  io::Configure(p, {}, sets);
  return p;
}

// the JSON text of `reservoir-bench --format json`, with the spectral radius of g W^rec added.
std::string RunBenchmark(const std::vector<std::string>& sets) {
  const BenchmarkParams p = BenchmarkFrom(sets);
  reservoir::BenchmarkResult r;
  {
    nb::gil_scoped_release release;
    r = reservoir::RunBenchmark(p);
  }
  nlohmann::json j = reservoir::BenchmarkJson(r);
  j["spectral_radius"] = r.spectral_radius;
  return j.dump();
}

std::pair<VectorXd, MatrixXd> BenchmarkData(const std::vector<std::string>& sets) {
  const BenchmarkParams p = BenchmarkFrom(sets);
  reservoir::BenchmarkData d = reservoir::MakeBenchmarkData(p, reservoir::BenchmarkDataSeed(p));
  return {std::move(d.u), std::move(d.y)};
}

}  // namespace

void BindReservoir(nb::module_& m) {
  using nb::arg;
  nb::class_<Sarn>(m, "Sarn")
      .def(nb::init<const std::vector<std::string>&, bool, bool>(), arg("sets"),
           arg("benchmark") = false, arg("bias") = true)
      .def("step", &Sarn::Step, arg("u"))
      .def("states", &Sarn::States, arg("u"), nb::call_guard<nb::gil_scoped_release>())
      .def("fit", &Sarn::Fit, arg("u"), arg("y"), arg("warmup"), arg("ridge"),
           nb::call_guard<nb::gil_scoped_release>())
      .def("train", &Sarn::Train, arg("u"), arg("y"), arg("warmup"),
           nb::call_guard<nb::gil_scoped_release>())
      .def("run", &Sarn::Run, arg("u"), nb::call_guard<nb::gil_scoped_release>())
      .def("pretrain", &Sarn::Pretrain, arg("u"), arg("sets"))
      .def("reset", &Sarn::Reset)
      .def("reset_readout", &Sarn::ResetReadout)
      .def_prop_rw("w_out", &Sarn::w_out, &Sarn::set_w_out)
      .def_prop_ro("features", &Sarn::features)
      .def_prop_ro("bias", &Sarn::bias)
      .def("params", &Sarn::params)
      .def_prop_ro("units", [](const Sarn& s) { return s.res().units(); })
      .def_prop_ro("inputs", [](const Sarn& s) { return s.res().inputs(); })
      .def_prop_ro("w_in", [](const Sarn& s) { return MatrixXd(s.res().w_in()); })
      .def_prop_ro("w_rec", [](const Sarn& s) { return MatrixXd(s.res().w_rec()); })
      .def_prop_ro("bias_b", [](const Sarn& s) { return VectorXd(s.res().bias()); })
      .def_prop_ro("a", [](const Sarn& s) { return VectorXd(s.res().a()); })
      .def_prop_ro("b", [](const Sarn& s) { return VectorXd(s.res().b()); })
      .def_prop_ro("tau", [](const Sarn& s) { return VectorXd(s.res().tau()); })
      .def_prop_ro("x", [](const Sarn& s) { return VectorXd(s.res().x()); })
      .def_prop_ro("r", [](const Sarn& s) { return VectorXd(s.res().r()); })
      .def_prop_ro("spectral_radius",
                   [](const Sarn& s) { return s.res().EffectiveSpectralRadius(); });
  m.def("run_benchmark", &RunBenchmark, arg("sets"));
  m.def("benchmark_data", &BenchmarkData, arg("sets"));
  m.def(
      "narma10",
      [](const VectorXd& u) {
        VectorXd y;
        if (!reservoir::Narma10(u, y)) throw UserError("the NARMA-10 series diverged");
        return y;
      },
      arg("u"));
  m.def("mackey_glass", &reservoir::MackeyGlass, arg("samples"), arg("x0") = 1.2);
}

}  // namespace sarnwalk::python
