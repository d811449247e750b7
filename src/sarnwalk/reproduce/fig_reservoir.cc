// Fig. 3: the prediction error of the right front leg's forward model (R0, the paper's R1) against
// the reservoir scaling g and the reservoir size N, over several reservoir seeds; the firing-rate
// distribution before and after intrinsic plasticity; the time constants before and after their
// adaptation.
//
// One study point (g, N, seed): a fresh SARN forward model with that spectral radius of g W^rec
// (the forward model scales W^rec to a radius; docs/deviations.md), N neurons and that reservoir
// seed, pre-trained (IP and time constants) and trained online on the first block of one gait of
// the recorded training walk, as in the training protocol; its MSE is that of the a-priori
// prediction over the block's last eval_ticks. The point's MSE is the mean over the three gaits.
#include <cmath>
#include <limits>

#include "sarnwalk/common/error.h"
#include "sarnwalk/forward_model/registry.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"
#include "sarnwalk/reproduce/figures.h"
#include "sarnwalk/reproduce/parallel.h"
#include "sarnwalk/reproduce/stats.h"
#include "sarnwalk/reservoir/pretraining.h"

namespace sarnwalk::reproduce {
namespace {

constexpr int kLeg = 0;  // R0, the right front leg (the paper's R1)
constexpr const char* kFig = "fig3";

struct StudyPoint {
  double g = 0.95;
  int units = 30;
  std::uint64_t seed = 1;
};

// the efference copy and contact of leg kLeg over ticks [from, from + n) of the walk.
void Stretch(const experiment::WalkRecord& walk, long from, long n, Eigen::VectorXd& u,
             Eigen::VectorXd& fc) {
  u.resize(n);
  fc.resize(n);
  for (long i = 0; i < n; ++i) {
    u[i] = walk.ctr[from + i][kLeg];
    fc[i] = walk.fc[from + i][kLeg];
  }
}

double StudyMse(const experiment::WalkRecord& walk, const experiment::TrainingParams& tp,
                const StudyPoint& point) {
  forward_model::SarnModelParams p = tp.models.sarn;
  p.sarn.reservoir.units = point.units;
  p.sarn.reservoir.spectral_radius = point.g;
  double sum = 0;
  for (int slot = 0; slot < forward_model::kNumGaitSlots; ++slot) {
    Eigen::VectorXd u, fc;
    Stretch(walk, static_cast<long>(slot) * tp.gait_block, tp.gait_block, u, fc);
    forward_model::SarnForwardModel model(p, point.seed);
    model.Prepare(u);
    model.ResetState();
    model.SelectGait(slot);
    double sq = 0;
    for (int t = 0; t < tp.gait_block; ++t) {
      const double e = model.Train(u[t], fc[t]) - fc[t];
      if (t >= tp.gait_block - tp.eval_ticks) sq += e * e;
    }
    if (!model.failure().empty()) throw UserError("fig3 study: " + model.failure());
    sum += sq / tp.eval_ticks;
  }
  return sum / forward_model::kNumGaitSlots;
}

struct Sweep {
  std::vector<double> values;            // g or N
  std::vector<std::vector<double>> mse;  // per value, per seed; NaN = no recurrent weights drawn
};

std::vector<double> Finite(const std::vector<double>& x) {
  std::vector<double> out;
  for (double v : x) {
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

// the study over `values` of one parameter (`set` puts a value into a point), seeds 1..seeds.
Sweep RunSweep(FigureContext& c, const std::vector<double>& values, int seeds,
               void (*set)(StudyPoint&, double)) {
  const experiment::WalkRecord& walk = c.Walk();
  Sweep s{values, std::vector<std::vector<double>>(values.size(), std::vector<double>(seeds))};
  const int n = static_cast<int>(values.size()) * seeds;
  ParallelFor(n, c.jobs(), [&](int i) {
    StudyPoint point;
    set(point, values[i / seeds]);
    point.seed = static_cast<std::uint64_t>(i % seeds + 1);
    try {
      s.mse[i / seeds][i % seeds] = StudyMse(walk, c.training_params(), point);
    } catch (const UserError&) {  // a draw without recurrent weights (small N) cannot be scaled
      s.mse[i / seeds][i % seeds] = std::numeric_limits<double>::quiet_NaN();
    }
  });
  return s;
}

io::Table SweepTable(const Sweep& s, const std::string& name) {
  io::Table t{{name, "seed", "mse"}, {}};
  for (std::size_t v = 0; v < s.values.size(); ++v) {
    for (std::size_t k = 0; k < s.mse[v].size(); ++k) {
      t.rows.push_back({s.values[v], static_cast<double>(k + 1), s.mse[v][k]});
    }
  }
  return t;
}

double MeanAt(const Sweep& s, double value) {
  for (std::size_t v = 0; v < s.values.size(); ++v) {
    if (s.values[v] == value) return Mean(Finite(s.mse[v]));
  }
  throw std::logic_error("no study point at " + FormatNumber(value));
}

nlohmann::json SweepNumbers(const Sweep& s, const char* name) {
  nlohmann::json j = nlohmann::json::array();
  for (std::size_t v = 0; v < s.values.size(); ++v) {
    const auto ok = Finite(s.mse[v]);
    j.push_back({{name, s.values[v]},
                 {"mean_mse", Num(Mean(ok))},
                 {"sd_mse", Num(SampleSd(ok))},
                 {"seeds_without_recurrent_weights", s.mse[v].size() - ok.size()}});
  }
  return j;
}

Panel ScalingPanel(FigureContext& c, int seeds) {
  const std::vector<double> g =
      c.quick() ? std::vector<double>{0.1, 0.5, 0.95, 1.2}
                : std::vector<double>{0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 1.0, 1.1, 1.2, 1.5};
  const Sweep s = RunSweep(c, g, seeds, [](StudyPoint& p, double v) { p.g = v; });
  Panel p;
  p.id = "fig3a";
  p.title = "prediction error against the scaling g of the recurrent weights";
  p.paper =
      "small g is worse than g close to 1; no significant change for g > 1 (chaotic "
      "domain) thanks to intrinsic plasticity; g = 0.95 chosen";
  const double at = MeanAt(s, 0.95), low = Mean(Finite(s.mse.front()));
  double worst_above = 0;  // largest relative difference to g = 0.95 among g > 1
  for (std::size_t v = 0; v < g.size(); ++v) {
    if (g[v] > 1.0)
      worst_above = std::max(worst_above, std::fabs(Mean(Finite(s.mse[v])) / at - 1.0));
  }
  std::size_t best = 0;
  for (std::size_t v = 0; v < g.size(); ++v) {
    if (Mean(Finite(s.mse[v])) < Mean(Finite(s.mse[best]))) best = v;
  }
  const bool small_worse = low > 1.1 * at, flat_above = worst_above <= 0.2;
  p.numbers = {{"points", SweepNumbers(s, "g")},
               {"seeds", seeds},
               {"best_g", g[best]},
               {"largest_change_above_1", worst_above}};
  p.measured = Format(
      "mean MSE %.4f at g = %g, %.4f at g = 0.95; for g > 1 within %.0f %% of "
      "g = 0.95; lowest mean at g = %g (%d reservoir seeds, mean of 3 gaits)",
      low, g.front(), at, 100 * worst_above, g[best], seeds);
  p.verdict = FromChecks(small_worse + flat_above, 2);
  p.reason = std::string("criteria: the smallest g more than 10 % worse than g = 0.95 (") +
             Holds(small_worse) + "); every g > 1 within 20 % of g = 0.95 (" + Holds(flat_above) +
             "). Here g is the spectral radius of g W^rec, to which the forward model scales its "
             "recurrent weights.";
  p.images = {"fig3/fig3a.png"};
  WriteTable(c, kFig, "g_sweep.csv", SweepTable(s, "g"));
  return p;
}

Panel SizePanel(FigureContext& c, int seeds) {
  const std::vector<double> n =
      c.quick() ? std::vector<double>{10, 30, 100} : std::vector<double>{10, 20, 30, 50, 75, 100};
  const Sweep s =
      RunSweep(c, n, seeds, [](StudyPoint& p, double v) { p.units = static_cast<int>(v); });
  Panel p;
  p.id = "fig3b";
  p.title = "prediction error against the reservoir size N";
  p.paper =
      "larger reservoirs tend to predict better, but N = 30 performs at the level of "
      "N = 100; N = 30 chosen (10 initializations)";
  const double m5 = MeanAt(s, 10), m30 = MeanAt(s, 30), m100 = MeanAt(s, 100);
  const bool larger_better = m5 > m30, thirty_enough = m30 <= 1.2 * m100;
  p.numbers = {{"points", SweepNumbers(s, "units")}, {"seeds", seeds}};
  p.measured = Format(
      "mean MSE %.4f at N = 10, %.4f at N = 30, %.4f at N = 100 (%d reservoir "
      "seeds, mean of 3 gaits)",
      m5, m30, m100, seeds);
  p.verdict = FromChecks(larger_better + thirty_enough, 2);
  p.reason = std::string("criteria: N = 10 worse than N = 30 (") + Holds(larger_better) +
             "); N = 30 within 20 % of N = 100 (" + Holds(thirty_enough) + ")";
  p.images = {"fig3/fig3b.png"};
  WriteTable(c, kFig, "n_sweep.csv", SweepTable(s, "units"));
  return p;
}

const forward_model::SarnForwardModel& SarnOf(const forward_model::ForwardModel& m) {
  return dynamic_cast<const forward_model::SarnForwardModel&>(m);
}

Panel IpPanel(FigureContext& c) {
  const auto& trained = SarnOf(*c.Training("sarn").models[kLeg]);
  const auto fresh = forward_model::FindForwardModel("sarn").make(c.training_params().models, kLeg);
  const long n = c.training_params().gait_block;
  Eigen::VectorXd u, fc;
  Stretch(c.Walk(), 0, n, u, fc);
  reservoir::Reservoir before = SarnOf(*fresh).sarn().reservoir;
  reservoir::Reservoir after = trained.sarn().reservoir;
  const Eigen::MatrixXd rb = reservoir::CollectStates(before, u);
  const Eigen::MatrixXd ra = reservoir::CollectStates(after, u);
  io::Table t{{"tick", "input"}, {}};
  for (int i = 0; i < rb.cols(); ++i) t.columns.push_back("before_" + std::to_string(i));
  for (int i = 0; i < ra.cols(); ++i) t.columns.push_back("after_" + std::to_string(i));
  for (long k = 0; k < n; ++k) {
    std::vector<double> row = {static_cast<double>(k), u[k]};
    for (int i = 0; i < rb.cols(); ++i) row.push_back(rb(k, i));
    for (int i = 0; i < ra.cols(); ++i) row.push_back(ra(k, i));
    t.rows.push_back(std::move(row));
  }
  WriteTable(c, kFig, "ip_states.csv", t);
  const auto& rep = trained.pretrain_report();
  const double target = c.training_params().models.sarn.pretrain.ip_params.exp_mean;
  const auto mean_s = [](const Eigen::MatrixXd& r) { return (1.0 + r.array()).mean() / 2.0; };
  Panel p;
  p.id = "fig3c";
  p.title = "firing rates before and after intrinsic plasticity (R0, wave block)";
  p.paper =
      "before IP the neuron's output follows the shape of its input distribution; after IP "
      "it follows a maximum-entropy, exponential-like distribution";
  p.numbers = {{"kl_before", Num(rep.kl_before)},
               {"kl_after", Num(rep.kl_after)},
               {"mean_s_before", Num(mean_s(rb))},
               {"mean_s_after", Num(mean_s(ra))},
               {"target_mean_s", target}};
  p.measured = Format(
      "KL divergence of the firing rates from the exponential target %.3f before, "
      "%.3f after; mean of (1 + r) / 2 %.3f before, %.3f after (target %.2f)",
      rep.kl_before, rep.kl_after, mean_s(rb), mean_s(ra), target);
  const bool halved = rep.kl_after < 0.5 * rep.kl_before, lower = rep.kl_after < rep.kl_before;
  p.verdict = halved ? Verdict::kReproduced : lower ? Verdict::kPartly : Verdict::kNotReproduced;
  p.reason =
      "criterion: IP at least halves the KL divergence from its exponential target. The "
      "input here is the CTr efference copy (mostly constant in stance), not the Gaussian "
      "input of the paper's example.";
  p.images = {"fig3/fig3c.png"};
  return p;
}

Panel TauPanel(FigureContext& c) {
  const auto& models = c.Training("sarn").models;
  const double tau0 = c.training_params().models.sarn.sarn.reservoir.tau_init;
  io::Table t{{"leg", "neuron", "tau_before", "tau_after"}, {}};
  std::vector<double> after;
  double ais_before = 0, ais_after = 0;
  for (int l = 0; l < kNumLegs; ++l) {
    const auto& m = SarnOf(*models[l]);
    const Eigen::VectorXd& tau = m.sarn().reservoir.tau();
    for (int i = 0; i < tau.size(); ++i) {
      t.rows.push_back({static_cast<double>(l), static_cast<double>(i), tau0, tau[i]});
      after.push_back(tau[i]);
    }
    ais_before += m.pretrain_report().ais_before / double(kNumLegs);
    ais_after += m.pretrain_report().ais_after / double(kNumLegs);
  }
  WriteTable(c, kFig, "tau.csv", t);
  Panel p;
  p.id = "fig3d";
  p.title = "time constants before and after adaptation (all legs)";
  p.paper =
      "the individual neuron time constants are adapted from their initial values into a "
      "distribution (to raise each neuron's information storage)";
  const double sd = SampleSd(after);
  p.numbers = {{"tau_init", tau0},
               {"mean_after", Num(Mean(after))},
               {"sd_after", Num(sd)},
               {"min_after", Num(Quantile(after, 0.0))},
               {"max_after", Num(Quantile(after, 1.0))},
               {"ais_before", Num(ais_before)},
               {"ais_after", Num(ais_after)}};
  p.measured = Format(
      "all %zu time constants start at %g ticks; after adaptation mean %.2f, SD "
      "%.2f, range %.2f-%.2f ticks; mean active information storage %.3f -> "
      "%.3f nats",
      after.size(), tau0, Mean(after), sd, Quantile(after, 0.0), Quantile(after, 1.0), ais_before,
      ais_after);
  const bool spread = sd > 0.5, more_storage = ais_after > ais_before;
  p.verdict = FromChecks(spread + more_storage, 2);
  p.reason = std::string("criteria: the time constants spread out (SD > 0.5 ticks: ") +
             Holds(spread) + ") and the information storage rises (" + Holds(more_storage) +
             "). The adaptation rule is sarnwalk's approximation: the paper does not give it "
             "(docs/deviations.md).";
  p.images = {"fig3/fig3d.png"};
  return p;
}

}  // namespace

std::vector<Panel> ReservoirFigure(FigureContext& c) {
  const int seeds = c.quick() ? 3 : 10;
  return {ScalingPanel(c, seeds), SizePanel(c, seeds), IpPanel(c), TauPanel(c)};
}

}  // namespace sarnwalk::reproduce
