#include "sarnwalk/experiment/elastic_analysis.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "sarnwalk/control/reflexes.h"
#include "sarnwalk/experiment/statistics.h"
#include "sarnwalk/forward_model/registry.h"

namespace sarnwalk::experiment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kSarn = "sarn";
constexpr const char* kAdaptiveNeuron = "adaptive-neuron";

struct Trial {
  int seed = 0;
  TrialResult r;
  double tau = 0;     // s, the trial's duration
  double goal_m = 0;  // m, the goal line's distance from the course's centre
};

// course, forward_model, reflex_rule, elasticity
using Key = std::vector<std::string>;

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::map<Key, std::vector<Trial>> Group(const ExperimentResult& result) {
  std::map<Key, std::vector<Trial>> out;
  for (const SweepRecord& rec : result.records) {
    const nlohmann::json& s = rec.summary;
    const nlohmann::json& l = s["labels"];
    Trial t{.seed = s.value("seed", 0), .r = ResultFromJson(s)};
    t.tau = s.contains("trial_params") ? s["trial_params"].value("duration", t.r.sim_time_s)
                                       : t.r.sim_time_s;
    t.goal_m = s.value("goal_x_m", kNaN);
    out[{l.value("course", ""), l.value("forward_model", ""), l.value("reflex_rule", ""),
         l.value("elasticity", "")}]
        .push_back(t);
  }
  return out;
}

Outcome ToOutcome(const Trial& t) {
  return {.time = t.r.success ? t.r.traverse_time_s : t.r.sim_time_s, .success = t.r.success};
}

double FlatSpeed(const std::vector<Trial>& flat) {
  double sum = 0;
  for (const Trial& t : flat)
    sum += t.r.distance_m / t.r.sim_time_s / static_cast<double>(flat.size());
  return flat.empty() ? kNaN : sum;
}

// `hard_speed`: the arm's speed on hard flat ground (elasticity 1).
nlohmann::json RoughCell(const std::vector<Trial>& trials, double flat_speed, double hard_speed) {
  int falls = 0, timeouts = 0, errors = 0;
  std::vector<double> times;
  std::vector<Outcome> outcomes;
  double relative = 0, tau = 0;
  for (const Trial& t : trials) {
    outcomes.push_back(ToOutcome(t));
    tau = std::max(tau, t.tau);
    if (t.r.success) {
      times.push_back(t.r.traverse_time_s);
      relative += t.r.traverse_time_s * hard_speed / t.goal_m;
    } else if (t.r.status != "ok") {
      ++errors;
    } else if (t.r.fell) {
      ++falls;
    } else {
      ++timeouts;
    }
  }
  const std::vector<SurvivalStep> km = KaplanMeier(outcomes);
  nlohmann::json survival = nlohmann::json::array({{0.0, 1.0}});
  for (const SurvivalStep& s : km) survival.push_back({s.time, s.survival});
  return {{"falls", falls},
          {"timeouts", timeouts},
          {"median_success_time_s", Number(Quantile(times, 0.5))},
          {"q1_success_time_s", Number(Quantile(times, 0.25))},
          {"q3_success_time_s", Number(Quantile(times, 0.75))},
          {"tau_s", tau},
          {"rmst_s", Number(trials.empty() ? kNaN : RestrictedMean(km, tau))},
          {"survival", survival},
          {"flat_speed_m_s", Number(flat_speed)},
          {"relative_time",
           Number(times.empty() ? kNaN : relative / static_cast<double>(times.size()))}};
}

// sarn's trials `a` against the adaptive neuron's `b`, paired by seed.
nlohmann::json Compare(const std::vector<Trial>& a, const std::vector<Trial>& b) {
  std::map<int, const Trial*> by_seed;
  for (const Trial& t : b) by_seed[t.seed] = &t;
  std::vector<Outcome> x, y;
  std::vector<double> tx, ty;
  int sarn_faster = 0, an_faster = 0;
  for (const Trial& t : a) {
    if (!by_seed.count(t.seed)) continue;
    x.push_back(ToOutcome(t));
    y.push_back(ToOutcome(*by_seed[t.seed]));
    tx.push_back(x.back().success ? x.back().time : t.tau);  // a failure counts as the duration
    ty.push_back(y.back().success ? y.back().time : by_seed[t.seed]->tau);
    sarn_faster += tx.back() < ty.back();
    an_faster += tx.back() > ty.back();
  }
  const RatioInterval ci = BootstrapRatio(x, y, {});
  const SignedRankTest w = WilcoxonSignedRank(tx, ty);
  return {{"pairs", x.size()},
          {"ratio_of_means", Number(ci.estimate)},
          {"ratio_ci_lo", Number(ci.lo)},
          {"ratio_ci_hi", Number(ci.hi)},
          {"bootstrap_resamples_used", ci.used},
          {"wilcoxon_n", w.n},
          {"wilcoxon_w_plus", w.w_plus},
          {"wilcoxon_z", Number(w.z)},
          {"wilcoxon_p", Number(w.p)},
          {"sarn_faster", sarn_faster},
          {"adaptive_neuron_faster", an_faster},
          {"sign_test_p", SignTestP(sarn_faster, an_faster)}};
}

std::string OwnRule(const std::string& fm) {
  return std::string(forward_model::FindForwardModel(fm).reflex_rule);
}

nlohmann::json Comparisons(const std::map<Key, std::vector<Trial>>& groups) {
  nlohmann::json out = nlohmann::json::array();
  const auto trials = [&](const std::string& fm, const std::string& rule, const std::string& e) {
    const auto it = groups.find({"rough", fm, rule, e});
    return it == groups.end() ? std::vector<Trial>() : it->second;
  };
  for (const char* e : {"1", "5", "10"}) {
    for (size_t r = 1; r <= control::kReflexRuleNames.size(); ++r) {
      const bool own = r == control::kReflexRuleNames.size();
      const std::string rule = own ? "own" : std::string(control::kReflexRuleNames[r]);
      const std::vector<Trial> a = trials(kSarn, own ? OwnRule(kSarn) : rule, e);
      const std::vector<Trial> b =
          trials(kAdaptiveNeuron, own ? OwnRule(kAdaptiveNeuron) : rule, e);
      if (a.empty() || b.empty()) continue;
      nlohmann::json c = {{"reflex_rule", rule}, {"elasticity", std::stod(e)}};
      c.update(Compare(a, b));
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

std::vector<ElasticArm> ElasticArms() {
  std::vector<ElasticArm> arms;
  for (const auto& kind : forward_model::ForwardModelRegistry()) {
    for (size_t r = 1; r < control::kReflexRuleNames.size(); ++r) {  // every rule but auto
      arms.push_back({std::string(kind.name), std::string(control::kReflexRuleNames[r])});
    }
  }
  arms.push_back({std::string(forward_model::kNoForwardModel), "none"});
  return arms;
}

nlohmann::json ElasticAnalysisJson(const ExperimentResult& result) {
  const auto groups = Group(result);
  nlohmann::json conditions = nlohmann::json::array();
  for (const ConditionSummary& c : result.conditions) {
    Key key;
    for (const auto& [k, v] : c.labels) key.push_back(v);
    Key flat = key;
    flat[0] = "flat";
    const auto it = groups.find(flat);
    const double speed = it == groups.end() ? kNaN : FlatSpeed(it->second);
    flat[3] = "1";
    const auto hard = groups.find(flat);
    const double hard_speed = hard == groups.end() ? kNaN : FlatSpeed(hard->second);
    if (key[0] == "flat") {
      conditions.push_back({{"flat_speed_m_s", Number(speed)}});
      continue;
    }
    nlohmann::json j = RoughCell(groups.at(key), speed, hard_speed);
    j["registry_pairing"] = key[1] != forward_model::kNoForwardModel && OwnRule(key[1]) == key[2];
    conditions.push_back(j);
  }
  return {{"conditions", conditions}, {"comparisons", Comparisons(groups)}};
}

std::string ElasticAnalysisText(const ExperimentResult& result) {
  const nlohmann::json a = ElasticAnalysisJson(result);
  const auto num = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : kNaN; };
  std::string out =
      "\nrough terrain (failures: falls / time-outs; times in s over successes; RMST up to the "
      "duration; rel = time / flat-ground time for the same distance)\n";
  char buf[320];
  std::snprintf(buf, sizeof buf, "%-16s %-15s %4s %5s %9s %14s %22s %7s %5s %6s\n", "model", "rule",
                "e", "succ", "fall/tout", "mean +- SD", "median [IQR]", "RMST", "rel", "flat");
  out += buf;
  for (size_t k = 0; k < result.conditions.size(); ++k) {
    const ConditionSummary& c = result.conditions[k];
    if (c.labels[0].second != "rough") continue;
    const nlohmann::json& j = a["conditions"][k];
    std::snprintf(
        buf, sizeof buf,
        "%-16s %-15s %4s %2d/%-2d %4d/%-4d %6.1f +- %5.1f %6.1f [%5.1f, %5.1f] %7.1f %5.2f "
        "%6.3f%s\n",
        c.labels[1].second.c_str(), c.labels[2].second.c_str(), c.labels[3].second.c_str(),
        c.successes, c.trials, j["falls"].get<int>(), j["timeouts"].get<int>(), c.mean_time_s,
        c.sd_time_s, num(j["median_success_time_s"]), num(j["q1_success_time_s"]),
        num(j["q3_success_time_s"]), num(j["rmst_s"]), num(j["relative_time"]),
        num(j["flat_speed_m_s"]), j["registry_pairing"].get<bool>() ? "  (own rule)" : "");
    out += buf;
  }
  out +=
      "\nsarn vs adaptive-neuron, paired by seed (ratio = mean success time sarn / adaptive "
      "neuron, bootstrap 95 % CI; p: Wilcoxon signed-rank and sign test, failure = duration)\n";
  std::snprintf(buf, sizeof buf, "%-15s %4s %22s %9s %9s %12s\n", "rule", "e", "ratio [95 % CI]",
                "p(W)", "p(sign)", "faster s/a");
  out += buf;
  for (const nlohmann::json& c : a["comparisons"]) {
    std::snprintf(buf, sizeof buf, "%-15s %4g %6.2f [%5.2f, %5.2f] %9.3g %9.3g %5d / %-5d\n",
                  c["reflex_rule"].get<std::string>().c_str(), c["elasticity"].get<double>(),
                  num(c["ratio_of_means"]), num(c["ratio_ci_lo"]), num(c["ratio_ci_hi"]),
                  num(c["wilcoxon_p"]), num(c["sign_test_p"]), c["sarn_faster"].get<int>(),
                  c["adaptive_neuron_faster"].get<int>());
    out += buf;
  }
  return out;
}

}  // namespace sarnwalk::experiment
