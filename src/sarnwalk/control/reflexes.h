#pragma once
// Searching, elevation and backbone-joint control driven by the forward models' prediction error
// (Dasgupta et al. 2015 section 4.2, eq. 7, Figs. 6-8): one tick of the units below.
//
//   reflex_leg.h             Delta = RF - FC (eq. 7), the phase test, S and E with their resets
//   reflex_dead_band.h       the dead-band rule (the SARN models' default)
//   reflex_manoonpong2013.h  the manoonpong2013 rule (the adaptive-neuron models' default) and the
//                            original controller's offset mapping and elevator
//   reflex_dasgupta2015.h    the dasgupta2015 rule (the authors' reservoir controller)
//   gap_crossing.h           backbone mode gap
//   climbing.h               backbone mode climb, and the stance lift and swing reach of its legs
// docs/reflexes.md has the measurements behind the defaults and a table from each equation to
// its function.
//
// One tick (StepReflexes):
//   1. every leg: phase, resets at the start of a swing, the rule's accumulation, S_peak;
//   2. backbone mode gap: gap crossing only (searching and elevation are off, as in the original
//      gap controller);
//      otherwise every leg: the rule's searching offsets (stance) [+ stance lift], the rule's
//      elevation [+ swing reach], and in mode climb the climbing backbone ([...] climb only);
//   3. listen_only: the adaptation of step 2 is dropped (no offsets, normal backbone).
// The rule is chosen once (MakeReflexRule); Reflexes::Step dispatches on it once per tick, the
// loops over the legs are compiled per rule.
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/climbing.h"
#include "sarnwalk/control/gap_crossing.h"
#include "sarnwalk/control/reflex_dasgupta2015.h"
#include "sarnwalk/control/reflex_dead_band.h"
#include "sarnwalk/control/reflex_leg.h"
#include "sarnwalk/control/reflex_manoonpong2013.h"
#include "sarnwalk/neural/motor_mapping.h"

namespace sarnwalk::control {

enum class BackboneMode : int { kNone, kGap, kClimb, kCount };
inline constexpr std::array<std::string_view, 3> kBackboneModeNames = {"none", "gap", "climb"};

// how Delta accumulates; kAuto is resolved by ResolveReflexRule.
enum class ReflexRule : int { kAuto, kDeadBand, kManoonpong2013, kDasgupta2015 };
inline constexpr std::array<std::string_view, 4> kReflexRuleNames = {
    "auto", "dead-band", "manoonpong2013", "dasgupta2015"};

// the `reflex` section: the rule and every rule's parameters under one flat list of keys.
struct ReflexParams {
  std::string rule = "auto";  // auto, dead-band, manoonpong2013, dasgupta2015 (ResolveReflexRule)
  // per-kind overrides of the rule `auto` gives each kind of forward model (for comparisons that
  // change one arm only); auto = the kind's own rule in the forward-model registry
  // (forward_model/registry.h: dead-band for sarn, manoonpong2013 for adaptive-neuron)
  std::string rule_sarn = "auto";
  std::string rule_adaptive_neuron = "auto";
  DeadBandParams dead_band;   // dead_band ... elevate_memory (the caps serve every rule)
  ClimbLegParams climb_legs;  // elevate_stance_ctr, elevate_tc, elevate_tc_middle
  // posture (the original controller's body lift, applied by the adaptive controller in both
  // conditions, with and without forward models, from the first tick): constant offsets on every
  // leg's CTr and FTi range, + = leg down / tibia extended, like the searching offsets.
  double stance_ctr = 0.0;              // deg
  double stance_fti = 0.0;              // deg
  Manoonpong2013Params manoonpong2013;  // an_* (dasgupta2015 uses them too)
  Dasgupta2015Params dasgupta2015;      // rc_*
  // the rule accumulates S and E as always but nothing acts on them: no offsets, no elevator, the
  // backbone at its normal position (the calibration walks, experiment/calibration.h)
  bool listen_only = false;
  // backbone mode: none, gap, climb; not a configuration key of its own: a trial sets it from its
  // `backbone` parameter (auto = the course's default, sim/course_registry.cc)
  std::string backbone = "none";

  template <class V>
  void Visit(V& v) {
    v("rule", rule,
      {.doc = "how the prediction error accumulates (auto: the forward model's own, "
              "rule_sarn or rule_adaptive_neuron)",
       .choices = {"auto", "dead-band", "manoonpong2013", "dasgupta2015"}});
    v("rule_sarn", rule_sarn,
      {.doc = "the rule of the SARN models under rule = auto (auto: the registry's, dead-band)",
       .choices = {"auto", "dead-band", "manoonpong2013", "dasgupta2015"}});
    v("rule_adaptive_neuron", rule_adaptive_neuron,
      {.doc = "the rule of the adaptive-neuron models under rule = auto (auto: the registry's, "
              "manoonpong2013)",
       .choices = {"auto", "dead-band", "manoonpong2013", "dasgupta2015"}});
    dead_band.Visit(v);
    climb_legs.Visit(v);
    v("stance_ctr", stance_ctr,
      {.unit = "deg",
       .lo = -30.0,
       .hi = 45.0,
       .doc = "constant CTr offset of every leg (+ = down, lift_body_up)"});
    v("stance_fti", stance_fti,
      {.unit = "deg",
       .lo = -30.0,
       .hi = 60.0,
       .doc = "constant FTi offset of every leg (+ = extended)"});
    manoonpong2013.Visit(v);
    dasgupta2015.Visit(v);
    v("listen_only", listen_only,
      {.doc = "accumulate the errors but act on nothing (the calibration walks)"});
  }
};

// throws UserError for a name not in kBackboneModeNames.
BackboneMode ParseBackboneMode(std::string_view name);
// throws UserError for a name not in kReflexRuleNames.
ReflexRule ParseReflexRule(std::string_view name);

// the rule a controller uses (never kAuto): `rule`, or under `auto` the rule configured for the
// kind of its forward models (`rule_adaptive_neuron` for "adaptive-neuron", `rule_sarn` for any
// other; `auto` there: the kind's own rule in the forward-model registry). Without forward models
// (`model_kind` empty) the dead-band rule whatever `rule` says: the prediction is then the contact
// itself, which only that rule turns into zero error. Throws UserError for an unknown rule name.
ReflexRule ResolveReflexRule(const ReflexParams& p, std::string_view model_kind);

// the rule units, one of which a controller runs.
using ReflexRuleUnit = std::variant<DeadBandRule, Manoonpong2013Rule, Dasgupta2015Rule>;

// the unit of `rule` (not kAuto) with its parameters from `p`; `mi` is the CPG's MI (the
// dasgupta2015 rule's PID gains).
ReflexRuleUnit MakeReflexRule(ReflexRule rule, const ReflexParams& p, double mi);

// everything a tick needs besides the rule, fixed at construction.
struct ReflexSetup {
  BackboneMode mode = BackboneMode::kNone;
  ClimbLegParams climb_legs;
  GapParams gap;
  ClimbParams climb;
  bool listen_only = false;  // ReflexParams::listen_only
};

// the setup of `reflex.backbone` (throws UserError for an unknown mode).
ReflexSetup MakeReflexSetup(const ReflexParams& reflex, const GapParams& gap,
                            const ClimbParams& climb);

// the accumulators every rule shares, and the backbone units' state.
struct ReflexState {
  std::array<LegReflexState, kNumLegs> legs;
  GapState gap;
  ClimbState climb;
  double backbone_offset = 0;  // normalized, added to the normal position
};

// one tick with rule unit `rule` (a type of ReflexRuleUnit): updates `state` and the rule's own
// per-leg state from `in`, writes the adaptation for the next network step into `out`.
template <class Rule>
void StepReflexes(const ReflexSetup& setup, const ReflexInput& in, Rule& rule, ReflexState& state,
                  neural::LegAdaptation& out);

// a rule unit with its setup and state.
class Reflexes {
 public:
  Reflexes() = default;  // the dead-band rule, backbone mode none, defaults
  Reflexes(const ReflexSetup& setup, ReflexRuleUnit rule) : setup_(setup), rule_(std::move(rule)) {}

  // back to the state of construction.
  void Reset();
  // one tick (StepReflexes with the rule in use).
  void Step(const ReflexInput& in, neural::LegAdaptation& out);
  // a gait switch: the rule's MI (the dasgupta2015 rule's PID gains; the other rules have none).
  void SetMi(double mi);
  // a backbone-mode switch from the next tick on; a new mode starts its backbone unit from rest
  // (the gap crossing's counter and the climbing neurons at 0), the legs' accumulators are kept.
  void SetMode(BackboneMode mode);

  const ReflexSetup& setup() const { return setup_; }
  const ReflexRuleUnit& rule() const { return rule_; }
  const ReflexState& state() const { return state_; }

 private:
  ReflexSetup setup_;
  ReflexRuleUnit rule_;
  ReflexState state_;
};

}  // namespace sarnwalk::control
