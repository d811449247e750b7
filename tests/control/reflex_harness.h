#pragma once
// Runs control::Reflexes tick by tick for the reflex tests, with every leg's input given per tick.
#include <array>
#include <optional>
#include <variant>

#include "sarnwalk/control/reflexes.h"

namespace sarnwalk::control {

using Legs = LegValues;

inline Legs All(double v) {
  Legs a;
  a.fill(v);
  return a;
}

// the parameters are read at the first Tick, when the rule unit is made (MakeReflexRule).
struct Harness {
  ReflexParams reflex;
  GapParams gap;
  ClimbParams climb;
  BackboneMode mode = BackboneMode::kNone;
  ReflexRule rule = ReflexRule::kDeadBand;
  double mi = 0.06;    // the tetrapod gait's
  double pitch = 0.0;  // the body pitch of every tick, rad
  neural::LegAdaptation out;

  void Tick(const Legs& rf, const Legs& fc, const Legs& ctr, std::array<double, 2> range = {0, 0}) {
    if (!reflexes_) {
      reflexes_.emplace(ReflexSetup{mode, reflex.climb_legs, gap, climb, reflex.listen_only},
                        MakeReflexRule(rule, reflex, mi));
    }
    reflexes_->Step({rf, fc, ctr, range, pitch}, out);
  }
  const ReflexState& state() const { return reflexes_->state(); }
  const LegReflexState& leg(Leg l) const { return state().legs[l]; }
  // the rule's own state of leg `l`.
  template <class Rule>
  const typename Rule::LegState& own(Leg l) const {
    return std::get<Rule>(reflexes_->rule()).leg(l);
  }

 private:
  std::optional<Reflexes> reflexes_;
};

}  // namespace sarnwalk::control
