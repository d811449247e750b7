#include "sarnwalk/control/reflexes.h"

#include <algorithm>
#include <stdexcept>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"
#include "sarnwalk/forward_model/registry.h"

namespace sarnwalk::control {

BackboneMode ParseBackboneMode(std::string_view name) {
  return static_cast<BackboneMode>(IndexOfName(kBackboneModeNames, name, "backbone mode"));
}

ReflexRule ParseReflexRule(std::string_view name) {
  return static_cast<ReflexRule>(IndexOfName(kReflexRuleNames, name, "reflex rule"));
}

ReflexRule ResolveReflexRule(const ReflexParams& p, std::string_view model_kind) {
  const ReflexRule rule = ParseReflexRule(p.rule);  // checked in the control condition too
  if (model_kind.empty()) return ReflexRule::kDeadBand;
  if (rule != ReflexRule::kAuto) return rule;
  const std::string& per_kind = model_kind == forward_model::AdaptiveNeuronModel::kName
                                    ? p.rule_adaptive_neuron
                                    : p.rule_sarn;
  const ReflexRule chosen = ParseReflexRule(per_kind);
  if (chosen != ReflexRule::kAuto) return chosen;
  return ParseReflexRule(forward_model::FindForwardModel(model_kind).reflex_rule);
}

ReflexRuleUnit MakeReflexRule(ReflexRule rule, const ReflexParams& p, double mi) {
  switch (rule) {
    case ReflexRule::kDeadBand:
      return DeadBandRule(p.dead_band);
    case ReflexRule::kManoonpong2013:
      return Manoonpong2013Rule(p.manoonpong2013, p.dead_band.limits());
    case ReflexRule::kDasgupta2015:
      return Dasgupta2015Rule(p.dasgupta2015, p.manoonpong2013, p.dead_band.limits(), mi);
    case ReflexRule::kAuto:
      break;
  }
  throw std::invalid_argument("MakeReflexRule: the rule must be resolved (ResolveReflexRule)");
}

ReflexSetup MakeReflexSetup(const ReflexParams& reflex, const GapParams& gap,
                            const ClimbParams& climb) {
  return {ParseBackboneMode(reflex.backbone), reflex.climb_legs, gap, climb, reflex.listen_only};
}

namespace {

// step 1 for one leg: phase, resets at the start of a swing, accumulation, S_peak.
template <class Rule>
void AccumulateLeg(const ReflexInput& in, Leg leg, Rule& rule, LegReflexState& s) {
  const bool swing = InSwing(in.ctr_premotor[leg]);
  if (swing && !s.swing) {
    rule.StartSwing(leg, s);  // what the rule keeps of the ended step, before the resets
    StartSwing(s);
  }
  s.swing = swing;
  s.delta = in.rf[leg] - in.fc[leg];
  rule.Accumulate(leg, in.rf[leg], in.fc[leg], s);
  if (!s.swing) s.search_peak = std::max(s.search_peak, s.search);
}

// step 2 for one leg outside gap mode: the rule's offsets, with the climb mode's additions.
template <class Rule>
void ActLeg(const ReflexSetup& setup, const ReflexInput& in, Leg leg, const Rule& rule,
            LegReflexState& s, neural::LegAdaptation& out) {
  const bool climb = setup.mode == BackboneMode::kClimb;
  if (!s.swing) {
    rule.Search(leg, s, out);
    if (climb) {
      AddStanceLift(setup.climb_legs, leg, s, out);
      AddLeveling(setup.climb_legs, leg, in.pitch, out);
    }
  }
  rule.Elevate(leg, s, out);
  if (climb) AddSwingReach(setup.climb_legs, leg, s, out);
}

}  // namespace

template <class Rule>
void StepReflexes(const ReflexSetup& setup, const ReflexInput& in, Rule& rule, ReflexState& state,
                  neural::LegAdaptation& out) {
  out = neural::LegAdaptation{};
  for (int i = 0; i < kNumLegs; ++i) AccumulateLeg(in, static_cast<Leg>(i), rule, state.legs[i]);
  double bj = 0;
  if (setup.mode == BackboneMode::kGap) {
    bj = StepGapCrossing(setup.gap, state.legs, state.gap, out);
  } else {
    for (int i = 0; i < kNumLegs; ++i)
      ActLeg(setup, in, static_cast<Leg>(i), rule, state.legs[i], out);
    if (setup.mode == BackboneMode::kClimb) bj = StepClimbing(setup.climb, in, state.climb);
  }
  if (setup.listen_only) {
    out = neural::LegAdaptation{};
    bj = 0;
  }
  state.backbone_offset = bj;
  out.backbone = neural::kBackboneNormal + bj;
}

template void StepReflexes(const ReflexSetup&, const ReflexInput&, DeadBandRule&, ReflexState&,
                           neural::LegAdaptation&);
template void StepReflexes(const ReflexSetup&, const ReflexInput&, Manoonpong2013Rule&,
                           ReflexState&, neural::LegAdaptation&);
template void StepReflexes(const ReflexSetup&, const ReflexInput&, Dasgupta2015Rule&, ReflexState&,
                           neural::LegAdaptation&);

void Reflexes::Reset() {
  state_ = ReflexState{};
  std::visit([](auto& rule) { rule.Reset(); }, rule_);
}

void Reflexes::Step(const ReflexInput& in, neural::LegAdaptation& out) {
  std::visit([&](auto& rule) { StepReflexes(setup_, in, rule, state_, out); }, rule_);
}

void Reflexes::SetMi(double mi) {
  std::visit(
      [&](auto& rule) {
        if constexpr (requires { rule.SetMi(mi); }) rule.SetMi(mi);
      },
      rule_);
}

void Reflexes::SetMode(BackboneMode mode) {
  if (mode == setup_.mode) return;
  setup_.mode = mode;
  state_.gap = GapState{};
  state_.climb = ClimbState{};
}

}  // namespace sarnwalk::control
