#include "sarnwalk/experiment/gap_width.h"

#include <map>
#include <string>
#include <utility>

namespace sarnwalk::experiment {
namespace {

// one kind's widest crossed width and whether all narrower ones were crossed too; `rows` are
// (width, crossed) pairs sorted by width.
nlohmann::json KindSummary(const std::string& kind,
                           const std::vector<std::pair<double, bool>>& rows) {
  double widest = -1.0;
  for (const auto& [w, crossed] : rows) {
    if (crossed) widest = w;
  }
  bool every_narrower = widest >= 0.0;
  for (const auto& [w, crossed] : rows) {
    if (w < widest && !crossed) every_narrower = false;
  }
  nlohmann::json j = {{"forward_model", kind}, {"every_narrower", every_narrower}};
  if (widest < 0.0) {
    j["widest_width_m"] = j["share_of_trunk"] = j["share_of_leg_span"] = nullptr;
  } else {
    j["widest_width_m"] = widest;
    j["share_of_trunk"] = widest / kTrunkLength;
    j["share_of_leg_span"] = widest / kLegSpan;
  }
  return j;
}

}  // namespace

nlohmann::json GapWidthSummary(const std::vector<ConditionSummary>& conditions) {
  std::vector<std::string> kinds;
  std::map<std::string, std::map<double, bool>> crossed;  // kind -> width -> crossed
  for (const ConditionSummary& c : conditions) {
    const std::string& kind = c.label("forward_model");
    if (!crossed.count(kind)) kinds.push_back(kind);
    crossed[kind][std::stod(c.label("width"))] =
        c.trials > 0 && c.successes >= kGapCrossedShare * c.trials;
  }
  nlohmann::json models = nlohmann::json::array();
  for (const std::string& kind : kinds) {
    const auto& by_width = crossed[kind];
    models.push_back(KindSummary(kind, {by_width.begin(), by_width.end()}));
  }
  return {{"criterion", kGapCrossedShare},
          {"trunk_length_m", kTrunkLength},
          {"leg_span_m", kLegSpan},
          {"forward_models", models}};
}

nlohmann::json GapWidthAnalysis(const ExperimentResult& result) {
  return {{"summary", GapWidthSummary(result.conditions)}};
}

}  // namespace sarnwalk::experiment
