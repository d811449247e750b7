#pragma once
// The forward-model kinds, one list looked up by name: each entry makes a new model of its kind
// from the training parameters, reads a saved one back from its JSON (ForwardModel::ToJson writes
// it) and names the reflex rule the adaptive controller uses with it when the configuration leaves
// the rule to the model (reflex.rule = auto). Adding a kind: its model files, its parameter section
// in ForwardModelParams, its factory and one entry in kForwardModels.
#include <array>
#include <initializer_list>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/forward_model/forward_model.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"

namespace sarnwalk::forward_model {

// the parameters each kind is made from (the training sections "sarn" and "adaptive_neuron").
struct ForwardModelParams {
  SarnModelParams sarn;  // leg i draws its reservoir with sarn.sarn.reservoir.seed + i
  AdaptiveNeuronParams adaptive_neuron;

  template <class V>
  void Visit(V& v) {
    v.Section("sarn", sarn);
    v.Section("adaptive_neuron", adaptive_neuron);
  }
};

struct ForwardModelEntry {
  std::string_view name;         // "sarn", as ForwardModel::name() of its models
  std::string_view doc;          // one line
  std::string_view reflex_rule;  // the reflex rule of its models under reflex.rule = auto
  // a new, untrained model for leg `leg` (0 ... 5, in the order R0, R1, R2, L0, L1, L2).
  std::unique_ptr<ForwardModel> (*make)(const ForwardModelParams& params, int leg);
  // a model from its ToJson() form; throws UserError naming `where` (file and place) and the
  // problem.
  std::unique_ptr<ForwardModel> (*from_json)(const nlohmann::json& j, const std::string& where);
};

// the factories of the list below (registry.cc): leg i's reservoir is drawn with seed + i.
std::unique_ptr<ForwardModel> MakeSarnModel(const ForwardModelParams& params, int leg);
std::unique_ptr<ForwardModel> MakeAdaptiveNeuronModel(const ForwardModelParams& params, int leg);

// every kind, in the order listed in messages; the first is the default.
inline constexpr std::array<ForwardModelEntry, 2> kForwardModels = {{
    {SarnForwardModel::kName, "self-adaptive reservoir (SARN) with one readout per gait",
     "dead-band", &MakeSarnModel, &SarnForwardModel::FromJson},
    {AdaptiveNeuronModel::kName, "one recurrent adaptive neuron per gait (Manoonpong et al. 2013)",
     "manoonpong2013", &MakeAdaptiveNeuronModel, &AdaptiveNeuronModel::FromJson},
}};

// the kind trained and used when none is named.
inline constexpr std::string_view kDefaultForwardModel = kForwardModels[0].name;
// the name that stands for no forward model: the control condition of the adaptive controller.
inline constexpr std::string_view kNoForwardModel = "none";

namespace detail {
template <class Indexes>
struct ForwardModelChoices;
template <size_t... I>
struct ForwardModelChoices<std::index_sequence<I...>> {
  static constexpr std::initializer_list<std::string_view> kNames = {kForwardModels[I].name...};
  static constexpr std::initializer_list<std::string_view> kNamesAndNone = {
      kForwardModels[I].name..., kNoForwardModel};
};
}  // namespace detail

// the names of kForwardModels, as the choices of a parameter (common/params.h Spec::choices).
inline constexpr std::initializer_list<std::string_view> kForwardModelChoices =
    detail::ForwardModelChoices<std::make_index_sequence<kForwardModels.size()>>::kNames;

// the names of kForwardModels and kNoForwardModel (a trial's forward_model).
inline constexpr std::initializer_list<std::string_view> kForwardModelOrNoneChoices =
    detail::ForwardModelChoices<std::make_index_sequence<kForwardModels.size()>>::kNamesAndNone;

// kForwardModels.
std::span<const ForwardModelEntry> ForwardModelRegistry();

// the entry of `name`; throws UserError "unknown forward model 'x'; valid: sarn, adaptive-neuron".
const ForwardModelEntry& FindForwardModel(std::string_view name);

// "sarn, adaptive-neuron" (for messages and docs).
std::string ForwardModelNames();
// {"sarn", "adaptive-neuron"} (for command-line choices).
std::vector<std::string> ForwardModelNameList();

}  // namespace sarnwalk::forward_model
