// The factories of the forward-model list and the look-ups on it.
#include "sarnwalk/forward_model/registry.h"

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"

namespace sarnwalk::forward_model {

std::unique_ptr<ForwardModel> MakeSarnModel(const ForwardModelParams& p, int leg) {
  return std::make_unique<SarnForwardModel>(p.sarn, p.sarn.sarn.reservoir.seed + leg);
}

std::unique_ptr<ForwardModel> MakeAdaptiveNeuronModel(const ForwardModelParams& p, int) {
  return std::make_unique<AdaptiveNeuronModel>(p.adaptive_neuron);
}

std::span<const ForwardModelEntry> ForwardModelRegistry() { return kForwardModels; }

const ForwardModelEntry& FindForwardModel(std::string_view name) {
  return FindByName(ForwardModelRegistry(), name, "forward model");
}

std::string ForwardModelNames() { return JoinNames(ForwardModelRegistry()); }

std::vector<std::string> ForwardModelNameList() {
  std::vector<std::string> names;
  for (const auto& e : ForwardModelRegistry()) names.emplace_back(e.name);
  return names;
}

}  // namespace sarnwalk::forward_model
