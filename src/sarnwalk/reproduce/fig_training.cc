// Figs. 4 and 5: the online learning of the training walk (experiment/training.h).
//
// Fig. 4: the readout weights of the right front leg's forward model (R0, the paper's R1) to each
// of its three outputs z1 (wave), z2 (tetrapod), z3 (caterpillar), sampled every kEvery ticks of
// the online learning. A block has converged at the first tick after which the norm of its gait's
// weights stays within kConvergedBand of its value at the end of the block.
//
// Fig. 5: the efference copy, the contact and the prediction of every leg in each gait (the last
// kShownTicks of each gait's last block; the paper shows R0); the prediction MSE of every leg and
// gait (SARN and the adaptive neuron, the same walk); the lag of the contact behind the motor
// signal per gait (the shift L in [0, kMaxLag] that maximizes the correlation of FC(t + L) with
// -m_C(t) over the gait's last block); and the robustness to 2 % noise for 50 ticks and to a
// missing input for 40 ticks (experiment/robustness.h) on the last tetrapod block, after 300 ticks
// of warm-up.
#include <cmath>

#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/robustness.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"
#include "sarnwalk/reproduce/figures.h"
#include "sarnwalk/reproduce/stats.h"

namespace sarnwalk::reproduce {
namespace {

constexpr int kLeg = 0;  // R0, the right front leg (the paper's R1)
constexpr int kEvery = 5;
constexpr double kConvergedBand = 0.05;
constexpr int kShownTicks = 300;
constexpr int kMaxLag = 40;

int Column(const io::Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] == name) return static_cast<int>(i);
  }
  throw std::logic_error("no column " + name);
}

std::string GaitName(int slot) { return std::string(forward_model::kGaitSlotNames[slot]); }

// ticks after the block's start at which the sampled norms `norm` (one per kEvery ticks of the
// block) have converged.
int ConvergenceTick(const std::vector<double>& norm) {
  const double end = norm.back();
  int k = static_cast<int>(norm.size()) - 1;
  while (k > 0 && std::fabs(norm[k - 1] - end) <= kConvergedBand * std::fabs(end)) --k;
  return k * kEvery;
}

Panel WeightsPanel(FigureContext& c) {
  const auto& tp = c.training_params();
  experiment::TrainingParams p = tp;
  io::Table t{{"tick", "gait"}, {}};
  const int n = tp.models.sarn.sarn.reservoir.units;
  for (int z = 1; z <= 3; ++z) {
    for (int i = 0; i < n; ++i) t.columns.push_back(Format("z%d_w%d", z, i));
  }
  // per block, the sampled norm of its gait's weights; the largest weight of a readout not trained
  // yet (first cycle)
  std::vector<std::vector<double>> norms(3 * tp.cycles);
  double untrained_max = 0;
  // at each block's end after the first cycle: the largest norm of another gait's readout,
  // relative to the trained one's
  double others_ratio = 0;
  const experiment::TrainingObserver observer = [&](long tick, const control::LegModels& models) {
    if (tick % kEvery != 0) return;
    const auto& w = dynamic_cast<const forward_model::SarnForwardModel&>(*models[kLeg])
                        .sarn()
                        .readout.weights();
    const int block = static_cast<int>(tick / tp.gait_block), slot = block % 3;
    std::vector<double> row = {static_cast<double>(tick), static_cast<double>(slot)};
    for (int z = 0; z < 3; ++z) {
      for (int i = 0; i < n; ++i) row.push_back(w(i, z));
    }
    t.rows.push_back(std::move(row));
    norms[block].push_back(w.col(slot).norm());
    for (int z = slot + 1; block < 3 && z < 3; ++z) {
      untrained_max = std::max(untrained_max, w.col(z).cwiseAbs().maxCoeff());
    }
    if (block >= 3 && (tick + kEvery) % tp.gait_block < kEvery) {  // the block's last sample
      for (int z = 0; z < 3; ++z) {
        if (z != slot) others_ratio = std::max(others_ratio, w.col(z).norm() / w.col(slot).norm());
      }
    }
  };
  c.Log("    replaying the online learning, recording R0's readout weights");
  const auto result = experiment::LearnFromWalk(p, c.Walk(), {}, observer);
  if (result.status != "ok") throw UserError("fig4: training failed: " + result.reason);
  WriteTable(c, "fig4", "weights.csv", t);
  Panel panel;
  panel.id = "fig4-weights";
  panel.title = "readout weights of R0 to z1, z2, z3 while the gait changes";
  panel.paper =
      "the weights to each gait's readout converge very quickly within the gait's "
      "block (no significant change of their norm); readouts of gaits not trained yet "
      "stay at zero, those of other gaits converge to about zero";
  nlohmann::json conv = nlohmann::json::array();
  int first_cycle_max = 0, all_max = 0;
  for (std::size_t b = 0; b < norms.size(); ++b) {
    const int tick = ConvergenceTick(norms[b]);
    conv.push_back({{"block", b}, {"gait", GaitName(static_cast<int>(b % 3))}, {"ticks", tick}});
    if (b < 3) first_cycle_max = std::max(first_cycle_max, tick);
    all_max = std::max(all_max, tick);
  }
  panel.numbers = {{"convergence", conv},
                   {"band", kConvergedBand},
                   {"gait_block", tp.gait_block},
                   {"first_cycle_max_ticks", first_cycle_max},
                   {"all_blocks_max_ticks", all_max},
                   {"untrained_readout_max_abs_weight", untrained_max},
                   {"other_readouts_norm_ratio_max", others_ratio}};
  panel.measured = Format(
      "the norm of the trained gait's weights is within %.0f %% of its block-end value "
      "after at most %d ticks in the first cycle (%d in all %zu blocks) of %d-tick blocks; "
      "largest weight of a readout not trained yet: %.3g; at the end of the later blocks "
      "another gait's readout has up to %.1f x the norm of the trained one",
      100 * kConvergedBand, first_cycle_max, all_max, norms.size(), tp.gait_block, untrained_max,
      others_ratio);
  const bool quick = first_cycle_max <= 0.4 * tp.gait_block, zero = untrained_max == 0.0;
  const bool others_small = others_ratio <= 0.25;
  const int held = quick + zero + others_small;
  panel.verdict = FromChecks(held, 3);
  panel.reason = std::string(
                     "criteria: every block of the first cycle converges within 40 % of "
                     "its length (") +
                 Holds(quick) + "); untrained readouts stay exactly 0 (" + Holds(zero) +
                 "); at each later block's end the other readouts' norms are at most 25 % of the "
                 "trained one's (" +
                 Holds(others_small) +
                 "). The readouts learn with RLS forgetting 0.999 (a memory of about 1000 ticks), "
                 "so their norms drift within a block; an inactive readout that learns the target "
                 "0 can do so with large weights that cancel";
  panel.images = {"fig4/fig4.png"};
  return panel;
}

// rows of the last kShownTicks of each gait's last block: tick, gait, then per leg m_C, FC, RF
// (SARN) and the adaptive neuron's RF.
io::Table SignalRows(const experiment::TrainingResult& sarn, const experiment::TrainingResult& an,
                     const experiment::TrainingParams& tp) {
  io::Table t{{"tick", "gait"}, {}};
  std::vector<std::pair<const io::Table*, int>> sources;  // the table and column of each value
  for (const auto leg : kLegNames) {
    const std::string l(leg);
    for (const char* what : {"ctr_", "fc_", "rf_"}) {
      t.columns.push_back(what + l);
      sources.emplace_back(&sarn.series, Column(sarn.series, what + l));
    }
    t.columns.push_back("rf_adaptive_neuron_" + l);
    sources.emplace_back(&an.series, Column(an.series, "rf_" + l));
  }
  const long last_cycle = static_cast<long>(tp.gait_block) * 3 * (tp.cycles - 1);
  for (int slot = 0; slot < 3; ++slot) {
    const long end = last_cycle + static_cast<long>(slot + 1) * tp.gait_block;
    for (long k = end - kShownTicks; k < end; ++k) {
      std::vector<double> row = {static_cast<double>(k), static_cast<double>(slot)};
      for (const auto& [table, column] : sources) row.push_back(table->rows[k][column]);
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

Panel SignalsPanel(FigureContext& c) {
  const auto& tp = c.training_params();
  const auto& sarn = c.Training("sarn");
  const auto& an = c.Training("adaptive-neuron");
  WriteTable(c, "fig5", "signals.csv", SignalRows(sarn, an, tp));
  PanelTable table{"prediction MSE over the last " + std::to_string(tp.eval_ticks) +
                       " ticks of each gait's last block: SARN / adaptive neuron",
                   {"leg"},
                   {}};
  for (int g = 0; g < 3; ++g) table.columns.push_back(GaitName(g));
  double worst = 0, mean_sarn = 0, mean_an = 0;
  int better = 0;
  for (int l = 0; l < kNumLegs; ++l) {
    std::vector<nlohmann::json> row = {std::string(kLegNames[l])};
    for (int g = 0; g < 3; ++g) {
      row.push_back(Format("%.4f / %.4f", sarn.mse[l][g], an.mse[l][g]));
      worst = std::max(worst, sarn.mse[l][g]);
      mean_sarn += sarn.mse[l][g] / (3 * kNumLegs);
      mean_an += an.mse[l][g] / (3 * kNumLegs);
      better += sarn.mse[l][g] < an.mse[l][g] ? 1 : 0;
    }
    table.rows.push_back(std::move(row));
  }
  Panel p;
  p.id = "fig5a-i";
  p.title = "efference copy, contact and prediction of R0 in the three gaits";
  p.paper =
      "the expected foot contact is precisely predicted at each time point in every gait, "
      "for the right front leg and the other legs, unlike the square wave of the adaptive "
      "neuron";
  p.numbers = {{"mean_mse_sarn", mean_sarn},
               {"mean_mse_adaptive_neuron", mean_an},
               {"worst_mse_sarn", worst},
               {"cells_sarn_better", better},
               {"cells", 3 * kNumLegs}};
  p.measured = Format(
      "prediction MSE, mean over 6 legs x 3 gaits: SARN %.4f (worst %.4f), "
      "adaptive neuron %.4f; SARN lower in %d of 18",
      mean_sarn, worst, mean_an, better);
  const bool accurate = worst < 0.1, all_better = better == 3 * kNumLegs;
  p.verdict = accurate && all_better   ? Verdict::kReproduced
              : accurate || better > 9 ? Verdict::kPartly
                                       : Verdict::kNotReproduced;
  p.reason = std::string("criteria: SARN's MSE below 0.1 for every leg and gait (") +
             Holds(accurate) + ") and below the adaptive neuron's in all 18 (" + Holds(all_better) +
             ")";
  p.images = {"fig5/fig5a-i.png", "fig5/legs.png"};
  p.tables = {table};
  return p;
}

// the lag (ticks) of FC behind -m_C over ticks [from, to) of leg kLeg.
int ContactLag(const io::Table& s, long from, long to) {
  const std::string leg(kLegNames[kLeg]);
  const int ctr = Column(s, "ctr_" + leg), fc = Column(s, "fc_" + leg);
  int best = 0;
  double best_corr = -2;
  for (int lag = 0; lag <= kMaxLag; ++lag) {
    std::vector<double> a, b;
    for (long k = from; k + lag < to; ++k) {
      a.push_back(-s.rows[k][ctr]);
      b.push_back(s.rows[k + lag][fc]);
    }
    const double ma = Mean(a), mb = Mean(b);
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      sab += (a[i] - ma) * (b[i] - mb);
      saa += (a[i] - ma) * (a[i] - ma);
      sbb += (b[i] - mb) * (b[i] - mb);
    }
    const double corr = sab / std::sqrt(saa * sbb);
    if (corr > best_corr) best_corr = corr, best = lag;
  }
  return best;
}

Panel LagPanel(FigureContext& c) {
  const auto& tp = c.training_params();
  const auto& s = c.Training("sarn").series;
  const long last_cycle = static_cast<long>(tp.gait_block) * 3 * (tp.cycles - 1);
  int lag[3];
  nlohmann::json lags;
  for (int g = 0; g < 3; ++g) {
    const long from = last_cycle + static_cast<long>(g) * tp.gait_block;
    lag[g] = ContactLag(s, from, from + tp.gait_block);
    lags[GaitName(g)] = lag[g];
  }
  Panel p;
  p.id = "fig5-lag";
  p.title = "lag of the foot contact behind the motor signal";
  p.paper =
      "the actual foot contact lags considerably behind the stance of the motor signal; the "
      "lag decreases as the gait frequency increases (wave < tetrapod < caterpillar)";
  p.numbers = {{"lag_ticks", lags}, {"max_lag_searched", kMaxLag}};
  p.measured = Format(
      "lag of FC behind -m_C (largest correlation): wave %d, tetrapod %d, "
      "caterpillar %d ticks",
      lag[0], lag[1], lag[2]);
  const bool lagged = lag[0] > 0 && lag[1] > 0 && lag[2] > 0;
  const bool decreasing = lag[0] > lag[1] && lag[1] > lag[2];
  const bool non_increasing = lag[0] >= lag[1] && lag[1] >= lag[2];
  p.verdict = lagged && decreasing                            ? Verdict::kReproduced
              : lagged && (non_increasing || lag[0] > lag[2]) ? Verdict::kPartly
                                                              : Verdict::kNotReproduced;
  p.reason = std::string("criteria: a lag in every gait (") + Holds(lagged) +
             "), strictly decreasing from wave to caterpillar (" + Holds(decreasing) + ")";
  p.images = {"fig5/fig5a-i.png"};
  return p;
}

Panel PerturbationPanel(FigureContext& c, const experiment::PerturbationParams& paper,
                        const std::string& id) {
  const auto& tp = c.training_params();
  const auto& walk = c.Walk();
  constexpr int kSlot = 1;  // tetrapod
  // the model runs kWarmup ticks before the shown stretch (its state starts at rest)
  constexpr long kWarmup = 300, kTicks = 600;
  const long from = static_cast<long>(tp.gait_block) * (3 * (tp.cycles - 1) + kSlot);
  std::vector<double> u, fc;
  for (long k = from; k < from + kWarmup + kTicks; ++k) {
    u.push_back(walk.ctr[k][kLeg]);
    fc.push_back(walk.fc[k][kLeg]);
  }
  experiment::PerturbationParams pp = paper;
  pp.start += kWarmup;
  const auto r = experiment::RunPerturbation(*c.Training("sarn").models[kLeg], kSlot, u, fc, pp);
  io::Table t{{"tick", "input_clean", "input", "clean", "corrupted", "fc"}, {}};
  double mse_clean = 0, mse_corrupted = 0;
  for (long k = kWarmup; k < kWarmup + kTicks; ++k) {
    t.rows.push_back(
        {static_cast<double>(k - kWarmup), u[k], r.input[k], r.clean[k], r.corrupted[k], fc[k]});
    mse_clean += (r.clean[k] - fc[k]) * (r.clean[k] - fc[k]) / kTicks;
    mse_corrupted += (r.corrupted[k] - fc[k]) * (r.corrupted[k] - fc[k]) / kTicks;
  }
  WriteTable(c, "fig5", id + ".csv", t);
  pp = paper;
  const bool noise = pp.kind == "noise";
  Panel p;
  p.id = id;
  p.title = noise ? "2 % Gaussian noise on the efference copy for 50 ticks"
                  : "efference copy missing for 40 ticks";
  p.paper = noise ? "despite the noise (ticks 300-350) the reservoir generates the correct "
                    "predicted contact"
                  : "although the motor signal is transiently missing (ticks 280-320), the "
                    "reservoir generates the desired contact considerably well and keeps the "
                    "temporal sequence";
  p.numbers = {{"start", pp.start},
               {"length", pp.length},
               {"recovery_ticks", r.recovery_ticks},
               {"max_deviation", r.max_deviation},
               {"mse_clean", mse_clean},
               {"mse_corrupted", mse_corrupted},
               {"tolerance", pp.tolerance},
               {"window", pp.window}};
  p.measured = Format(
      "R0, tetrapod: largest deviation from the clean prediction %.3f; MSE over "
      "%ld ticks %.4f clean, %.4f corrupted; back within %.2f of the clean "
      "windowed MSE %d ticks after the corruption ends",
      r.max_deviation, kTicks, mse_clean, mse_corrupted, pp.tolerance, r.recovery_ticks);
  const bool recovers = r.recovery_ticks >= 0 && r.recovery_ticks <= pp.window;
  const bool mild = mse_corrupted <= 1.5 * mse_clean;
  p.verdict = recovers && mild ? Verdict::kReproduced
              : recovers       ? Verdict::kPartly
                               : Verdict::kNotReproduced;
  p.reason = Format(
      "criteria: recovery within one window of %d ticks (%s); MSE with the "
      "corruption at most 1.5 x the clean one (%s).%s",
      pp.window, Holds(recovers).c_str(), Holds(mild).c_str(),
      noise ? ""
            : " A missing signal is an input of 0 here: the paper does not say "
              "what value the missing input took");
  p.images = {"fig5/" + id + ".png"};
  return p;
}

}  // namespace

std::vector<Panel> WeightsFigure(FigureContext& c) { return {WeightsPanel(c)}; }

std::vector<Panel> PredictionFigure(FigureContext& c) {
  experiment::PerturbationParams noise;  // 2 % for 50 ticks from 300 (the paper's)
  experiment::PerturbationParams missing;
  missing.kind = "missing";
  missing.start = 280;
  missing.length = 40;
  return {SignalsPanel(c), LagPanel(c), PerturbationPanel(c, noise, "fig5j"),
          PerturbationPanel(c, missing, "fig5k")};
}

}  // namespace sarnwalk::reproduce
