// Fig. 9, the behaviours table, the widest gap and the course families: the experiments of
// experiment/experiments.h (the same trials as `sarnwalk experiment NAME --trials N`, with the
// forward models trained by the report), counted per condition as successes, falls, time-outs (ran
// to the end without reaching the goal) and errors (numerical failures) apart, with the 95 % Wilson
// interval of the success rate and the mean, SD, median and interquartile range of the success
// times.
#include <algorithm>
#include <cmath>

#include "sarnwalk/experiment/elastic_analysis.h"
#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/experiment/gap_width.h"
#include "sarnwalk/experiment/generalization.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/reproduce/figures.h"
#include "sarnwalk/reproduce/stats.h"

namespace sarnwalk::reproduce {
namespace {

struct Counts {
  std::map<std::string, std::string> labels;
  int trials = 0, successes = 0, falls = 0, timeouts = 0, errors = 0;
  std::vector<double> times;  // s, success times
};

// the experiment's own counts per condition (experiments.h Summarize: successes, falls,
// time-outs, errors) with the success times of its records.
std::vector<Counts> Count(const experiment::ExperimentResult& r) {
  std::vector<Counts> out;
  for (const auto& c : r.conditions) {
    Counts k{{}, c.trials, c.successes, c.falls, c.timeouts, c.errors, {}};
    for (const auto& [name, value] : c.labels) k.labels[name] = value;
    for (const auto& rec : r.records) {
      const auto& s = rec.summary;
      bool match = s.value("success", false);
      for (const auto& [name, value] : k.labels) {
        match = match && s["labels"].value(name, "") == value;
      }
      if (match) k.times.push_back(s["traverse_time_s"].get<double>());
    }
    out.push_back(std::move(k));
  }
  return out;
}

nlohmann::json CountsJson(const Counts& k) {
  const Interval ci = WilsonInterval(k.successes, k.trials);
  nlohmann::json j = k.labels;
  j.update({{"trials", k.trials},
            {"successes", k.successes},
            {"falls", k.falls},
            {"timeouts", k.timeouts},
            {"errors", k.errors},
            {"success_ci95", {Round(ci.lo, 4), Round(ci.hi, 4)}},
            {"mean_time_s", Num(Round(Mean(k.times), 3))},
            {"sd_time_s", Num(Round(SampleSd(k.times), 3))},
            {"median_time_s", Num(Round(Quantile(k.times, 0.5), 3))},
            {"iqr_time_s",
             {Num(Round(Quantile(k.times, 0.25), 3)), Num(Round(Quantile(k.times, 0.75), 3))}}});
  return j;
}

std::string Rate(const Counts& k) {
  const Interval ci = WilsonInterval(k.successes, k.trials);
  return Format("%d/%d [%.2f, %.2f]", k.successes, k.trials, ci.lo, ci.hi);
}

std::string TimeText(const Counts& k) {
  if (k.times.empty()) return "-";
  return Format("%.1f +- %.1f (median %.1f)", Mean(k.times),
                k.times.size() > 1 ? SampleSd(k.times) : 0.0, Quantile(k.times, 0.5));
}

// the experiment `name` with `trials` seeds per condition (and `duration` s per trial, 0 = its
// default), its tables in the figure's folder.
experiment::ExperimentResult RunNamed(FigureContext& c, const std::string& figure,
                                      const std::string& name, int trials, double duration = 0) {
  experiment::ExperimentParams e;
  e.trials = trials;
  e.duration = duration;
  e.jobs = c.jobs();
  const experiment::ModelProvider models = [&c](const std::string& kind) { return c.Models(kind); };
  for (const char* kind : {"sarn", "adaptive-neuron"}) c.Models(kind);  // trained before threads
  const auto dir = c.Dir(figure);
  long last = -1;
  const auto progress = [&c, &last, &name](int done, int total) {
    if (done == total || done * 10 / total != last) {
      last = done * 10 / total;
      c.Log("    " + name + ": " + std::to_string(done) + " / " + std::to_string(total) +
            " trials");
    }
  };
  auto result = experiment::RunExperiment(experiment::FindExperiment(name), e, models,
                                          c.robot_xml(), {dir / "records", progress});
  io::WriteFileAtomic(dir / "trials.csv", experiment::TrialsCsv(result));
  io::WriteFileAtomic(dir / "conditions.json", experiment::ConditionsJson(result));
  return result;
}

const Counts& Find(const std::vector<Counts>& all, const std::string& key1, const std::string& v1,
                   const std::string& key2, const std::string& v2) {
  for (const auto& k : all) {
    if (k.labels.at(key1) == v1 && k.labels.at(key2) == v2) return k;
  }
  throw std::logic_error("no condition " + v1 + " " + v2);
}

PanelTable CountsTable(const std::vector<Counts>& all, const std::string& caption) {
  PanelTable t{caption, {}, {}};
  if (all.empty()) return t;
  for (const auto& [name, value] : all[0].labels) t.columns.push_back(name);
  for (const char* c : {"successes [95 % CI]", "falls", "time-outs", "errors",
                        "success time s: mean +- SD (median)"}) {
    t.columns.push_back(c);
  }
  for (const auto& k : all) {
    std::vector<nlohmann::json> row;
    for (const auto& [name, value] : k.labels) row.push_back(value);
    row.insert(row.end(), {Rate(k), k.falls, k.timeouts, k.errors, TimeText(k)});
    t.rows.push_back(std::move(row));
  }
  return t;
}

// <figure>/counts.json: every condition's counts (CountsJson), for the plots.
void WriteCounts(const FigureContext& c, const std::string& figure,
                 const std::vector<Counts>& counts) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& k : counts) j.push_back(CountsJson(k));
  io::WriteFileAtomic(c.Dir(figure) / "counts.json", j.dump(1) + "\n");
}

// trials per condition: the paper's 10, or 2 for a quick check.
int Trials(const FigureContext& c) { return c.quick() ? 2 : 10; }

}  // namespace

namespace {

// the Fig. 9 panel of the comparisons under `rules` ("own": each model with its own rule, the
// paper's setting; else the same rule for both): SARN significantly faster (the bootstrap
// interval of the time ratio below 1) on every surface under every rule, reproduced; on some
// surface under some rule, partly; nowhere, not reproduced.
Panel ComparisonPanel(const nlohmann::json& comparisons, const std::vector<std::string>& rules,
                      Panel p) {
  PanelTable t{"SARN / adaptive neuron, mean success time (successes only), paired seeds",
               {"reflex rule", "elasticity", "pairs", "ratio [95 % bootstrap CI]", "Wilcoxon p",
                "SARN faster / slower (seeds)"},
               {}};
  int significant = 0, cells = 0;
  std::string text;
  for (const auto& c : comparisons) {
    const std::string rule = c["reflex_rule"];
    if (std::find(rules.begin(), rules.end(), rule) == rules.end()) continue;
    const auto num = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : NAN; };
    const double ratio = num(c["ratio_of_means"]), hi = num(c["ratio_ci_hi"]);
    ++cells;
    significant += hi < 1.0 ? 1 : 0;
    t.rows.push_back(
        {rule, c["elasticity"], c["pairs"],
         Format("%.2f [%.2f, %.2f]", ratio, num(c["ratio_ci_lo"]), hi),
         Num(Round(num(c["wilcoxon_p"]), 4)),
         Format("%d / %d", c["sarn_faster"].get<int>(), c["adaptive_neuron_faster"].get<int>())});
    text += Format("%s%s e = %g: %.2f [%.2f, %.2f]", text.empty() ? "" : "; ", rule.c_str(),
                   c["elasticity"].get<double>(), ratio, num(c["ratio_ci_lo"]), hi);
  }
  p.measured = "time ratio SARN / adaptive neuron [95 % CI]: " + text;
  p.numbers["significant_cells"] = significant;
  p.numbers["cells"] = cells;
  p.verdict = FromChecks(significant, cells);
  p.reason = Format(
                 "criterion per surface and rule: the bootstrap interval of the ratio lies "
                 "below 1 (SARN faster; the paper: about 0.75); holds in %d of %d. Failures "
                 "(falls, time-outs) are counted apart in the table below",
                 significant, cells) +
             p.reason;
  p.tables = {t};
  return p;
}

}  // namespace

std::vector<Panel> ElasticFigure(FigureContext& c) {
  const int trials = Trials(c);
  const auto result = RunNamed(c, "fig9", "elastic-terrain", trials);
  std::vector<Counts> rough;
  for (const auto& k : Count(result)) {
    if (k.labels.at("course") == "rough") rough.push_back(k);
  }
  WriteCounts(c, "fig9", rough);
  const nlohmann::json comparisons = experiment::ElasticAnalysisJson(result)["comparisons"];
  io::WriteFileAtomic(c.Dir("fig9") / "comparisons.json", comparisons.dump(1) + "\n");
  Panel own;
  own.id = "fig9-own-rules";
  own.title = "each forward model with its own controller's reflex rule (the paper's setting)";
  own.paper =
      "over 10 trials per surface, the reservoir forward model crosses the uneven terrain "
      "about 25 % faster on average than the adaptive-neuron forward model";
  own.numbers = {{"trials", trials}};
  own.reason =
      ". Here the arms differ in the forward model and in the reflex rule with its "
      "fixed gains, so this compares controllers";
  own.images = {"fig9/fig9.png"};
  Panel same = own;
  same.id = "fig9-same-rule";
  same.title = "both forward models under the same reflex rule and gains";
  same.reason = ". The fair comparison: only the forward model differs (docs/reflexes.md)";
  own = ComparisonPanel(comparisons, {"own"}, own);
  same = ComparisonPanel(comparisons, {"dead-band", "manoonpong2013", "dasgupta2015"}, same);
  own.tables.push_back(
      CountsTable(rough, "every arm on the rough course (" + std::to_string(trials) + " seeds)"));
  return {own, same};
}

std::vector<Panel> BehavioursFigure(FigureContext& c) {
  const int trials = Trials(c);
  const auto counts = Count(RunNamed(c, "behaviours", "behaviours", trials));
  WriteCounts(c, "behaviours", counts);
  struct Claim {
    const char* course;
    const char* title;
    const char* paper;
  };
  const Claim claims[] = {
      {"gap", "gap course (15 cm and 11 cm)",
       "the forward models let the robot cross a 15 cm gap (the maximum cross-able distance, "
       "44 % of its body length) and an 11 cm gap"},
      {"rough", "rough terrain", "the robot walks over rough terrain with the forward models"},
      {"obstacle", "15 cm obstacle", "the robot climbs a 15 cm obstacle (86 % of its leg length)"},
      {"stairs", "stairs", "the robot climbs a flight of stairs"}};
  std::vector<Panel> out;
  for (const auto& cl : claims) {
    const auto& s = Find(counts, "course", cl.course, "forward_model", "sarn");
    const auto& n = Find(counts, "course", cl.course, "forward_model", "none");
    const Interval cs = WilsonInterval(s.successes, s.trials),
                   cn = WilsonInterval(n.successes, n.trials);
    Panel p;
    p.id = std::string("behaviours-") + cl.course;
    p.title = cl.title;
    p.paper = cl.paper;
    p.numbers = {{"sarn", CountsJson(s)}, {"none", CountsJson(n)}};
    p.measured = Format("with SARN %s, %s s; without forward models %s, %s s", Rate(s).c_str(),
                        TimeText(s).c_str(), Rate(n).c_str(), TimeText(n).c_str());
    const bool succeeds = s.successes >= 0.8 * s.trials;
    const bool mostly = s.successes >= 0.5 * s.trials;
    const bool needed = cs.lo > cn.hi;
    p.verdict = succeeds && needed               ? Verdict::kReproduced
                : succeeds || (mostly && needed) ? Verdict::kPartly
                                                 : Verdict::kNotReproduced;
    p.reason = Format(
        "criteria: SARN succeeds in at least 80 %% of the trials (%s); its 95 %% "
        "interval lies above that of the control condition, the same network "
        "without forward models (%s). Both: reproduced; the first alone, or the "
        "second with at least half the trials successful: partly",
        Holds(succeeds).c_str(), Holds(needed).c_str());
    p.images = {"behaviours/behaviours.png"};
    out.push_back(std::move(p));
  }
  out.front().tables = {
      CountsTable(counts, "every course, " + std::to_string(trials) + " seeds per condition")};
  return out;
}

std::vector<Panel> GapWidthFigure(FigureContext& c) {
  // 5 seeds per width (2 quick): 165 trials; `experiment gap-width` runs 10
  const int trials = c.quick() ? 2 : 5;
  const auto result = RunNamed(c, "gap-width", "gap-width", trials);
  const auto counts = Count(result);
  WriteCounts(c, "gap-width", counts);
  const nlohmann::json summary = experiment::GapWidthSummary(result.conditions);
  const auto widest = [&](const std::string& kind) {
    for (const auto& m : summary["forward_models"]) {
      if (m["forward_model"] == kind && m["widest_width_m"].is_number()) {
        return m["widest_width_m"].get<double>();
      }
    }
    return 0.0;  // not even the narrowest width
  };
  const double sarn = widest("sarn"), none = widest("none"), an = widest("adaptive-neuron");
  Panel p;
  p.id = "gap-width-widest";
  p.title = "the widest gap crossed (single gap, platforms 0.40 m deep)";
  p.paper =
      "15 cm is the maximum cross-able gap, 44 % of the body length, crossed with the "
      "reservoir forward models";
  p.numbers = {{"summary", summary}, {"trials", trials}};
  p.measured = Format(
      "widest width crossed in at least %.0f %% of %d trials: SARN %.2f m (%.0f %% "
      "of the trunk), no forward model %.2f m, adaptive neuron %.2f m",
      100 * experiment::kGapCrossedShare, trials, sarn, 100 * sarn / experiment::kTrunkLength, none,
      an);
  const bool crosses = sarn >= 0.15 - 1e-9, maximum = sarn <= 0.17 + 1e-9,
             needed = none < sarn - 1e-9;
  p.verdict = FromChecks(crosses + maximum + needed, 3);
  p.reason = "criteria: SARN crosses 15 cm (" + Holds(crosses) +
             "); nothing more than one 2 cm step wider (" + Holds(maximum) +
             "); the control condition's widest gap is narrower than SARN's (" + Holds(needed) +
             "). A width counts as crossed at 80 % of its trials; 0 m means not even the "
             "narrowest (0.10 m)";
  p.images = {"gap-width/gap-width.png"};
  p.tables = {CountsTable(counts, "every width, " + std::to_string(trials) + " seeds each")};
  // the control condition walked at 15 cm and at the first width it no longer crosses
  const double wide = std::round((none + experiment::kGapWidthStep) * 100.0) / 100.0;
  return {p, GapControlWalks(c, std::max(wide, 0.17))};
}

std::vector<Panel> GeneralizationFigure(FigureContext& c) {
  // 5 seeds per value; `experiment generalization` runs 10. Quick: 1 seed and 30 s per trial, a
  // check of the plumbing whose rates say nothing (most trials end before their goal)
  const int trials = c.quick() ? 1 : 5;
  const auto result =
      RunNamed(c, "generalization", "generalization", trials, c.quick() ? 30.0 : 0.0);
  WriteCounts(c, "generalization", Count(result));
  const nlohmann::json summary = experiment::GeneralizationSummary(result.conditions);
  Panel p;
  p.id = "generalization-families";
  p.title = "every course family swept over its parameter";
  p.paper =
      "each behaviour is shown on one course: 15 cm and 11 cm gaps, 8 cm rough terrain at "
      "elasticity 1, 5 and 10, a 15 cm obstacle, stairs; nothing is said of other sizes";
  PanelTable t{"SARN against its targets, " + std::to_string(trials) + " seeds per value",
               {"family", "fixed", "target range", "values under 80 %", "largest dip",
                "below the control condition at", "targets"},
               {}};
  std::string failing;
  for (const auto& f : summary["families"]) {
    t.rows.push_back(
        {f["family"], f["fixed"].dump(),
         Format("%.2f - %.2f", f["target"][0].get<double>(), f["target"][1].get<double>()),
         f["failing_values"].dump(), Round(f["largest_dip"].get<double>(), 2),
         f["below_control_at"].dump(), f["met"].get<bool>() ? "met" : "not met"});
    if (!f["met"].get<bool>())
      failing += (failing.empty() ? "" : ", ") + f["family"].get<std::string>();
  }
  const int met = summary["families_met"].get<int>(), total = summary["families_total"].get<int>();
  p.numbers = {{"summary", summary}, {"trials", trials}};
  p.measured = Format("%d of %d families meet SARN's targets%s%s", met, total,
                      failing.empty() ? "" : "; not met: ", failing.c_str());
  p.verdict = FromChecks(met, total);
  p.reason =
      "beyond the paper, so the criteria are the project's own targets for SARN in each family: "
      "at least 80 % success at every value up to the paper's value (the deep gap: up to the "
      "widest gap SARN crossed in the gap-width experiment; stair risers: up to 0.10 m), no rise "
      "of more than 20 points from a value to its harder neighbour, never below the control "
      "condition. All families: reproduced; some: partly";
  p.images = {"generalization/generalization.png"};
  p.tables = {std::move(t)};
  return {p};
}

}  // namespace sarnwalk::reproduce
