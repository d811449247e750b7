#include "sarnwalk/control/reflexes.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sarnwalk/common/error.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"

namespace sarnwalk::control {

BackboneMode ParseBackboneMode(std::string_view name) {
  for (size_t i = 0; i < kBackboneModeNames.size(); ++i) {
    if (kBackboneModeNames[i] == name) return static_cast<BackboneMode>(i);
  }
  throw UserError("unknown backbone mode '" + std::string(name) + "'; valid: none, gap, climb");
}

ReflexRule ParseReflexRule(std::string_view name) {
  for (size_t i = 0; i < kReflexRuleNames.size(); ++i) {
    if (kReflexRuleNames[i] == name) return static_cast<ReflexRule>(i);
  }
  throw UserError("unknown reflex rule '" + std::string(name) +
                  "'; valid: auto, dead-band, manoonpong2013, dasgupta2015");
}

namespace {

// one tick of each rule of reflexes.h for one leg in phase `s.swing` (the resets at the start of a
// swing are done by StepLeg).
void AccumulateDeadBand(const ReflexParams& p, LegReflexState& s) {
  if (s.swing) {
    s.elevate += std::max(-s.delta - p.dead_band, 0.0);
  } else {
    s.search += std::max(s.delta - p.dead_band, 0.0);
    s.search_peak = std::max(s.search_peak, s.search);
  }
}

void AccumulateManoonpong2013(const ReflexParams& p, double rf, double fc, LegReflexState& s) {
  s.foot_signal = forward_model::LowPassFootSignal(s.foot_signal, fc, p.an_foot_filter);
  const double e = 2.0 * rf - (1.0 - s.foot_signal);  // f - o_f
  if (!s.swing) {
    s.search += std::fabs(e);
    s.search_peak = std::max(s.search_peak, s.search);
  }
  if (e < 0) {
    s.elevate += -e;
  } else if (e > 0) {
    s.elevate = 0;
  }
}

void AccumulateDasgupta2015(const ReflexParams& p, double rf, double fc, LegReflexState& s) {
  s.foot_signal = forward_model::LowPassFootSignal(s.foot_signal, fc, p.an_foot_filter);
  s.predicted_signal = forward_model::LowPassFootSignal(s.predicted_signal, rf, p.an_foot_filter);
  const double e = s.foot_signal - s.predicted_signal;
  const double before = s.error_lp;
  s.error_lp = p.rc_error_lowpass * before + (1.0 - p.rc_error_lowpass) * e;
  const double magnitude = std::fabs(s.error_lp);
  if (s.swing) {
    s.elevate = s.error_lp < p.rc_elevate_below ? s.elevate + magnitude : 0.0;
    return;
  }
  s.elevate = 0;
  if (magnitude > p.rc_search_threshold) {
    const double kp = 10.0 + std::exp(11.0 * p.mi);
    const double kid = 0.5 + std::exp(11.0 * p.mi);  // ki = kd
    s.error_sum += magnitude;
    s.search =
        std::min(kp * magnitude + kid * s.error_sum + kid * (s.error_lp - before), p.rc_search_max);
  } else {
    s.search = 0;
  }
  s.search_peak = std::max(s.search_peak, s.search);
}

void StepLeg(const ReflexParams& p, ReflexRule rule, double rf, double fc, double ctr_premotor,
             LegReflexState& s) {
  const bool swing = ctr_premotor > -1.0;
  if (swing && !s.swing) {  // start of a swing: reset, remember the stance's peak
    s.search_peak_prev = s.search_peak;
    s.elevate_prev = s.elevate;  // own addition: E at the end of the previous swing
    s.search_prev = s.search;    // S (or A) at the last stance tick
    s.search_peak = 0;
    s.search = 0;
    s.elevate = 0;
    s.error_sum = 0;
  }
  s.swing = swing;
  s.delta = rf - fc;
  switch (rule) {
    case ReflexRule::kDeadBand:
      AccumulateDeadBand(p, s);
      break;
    case ReflexRule::kManoonpong2013:
      AccumulateManoonpong2013(p, rf, fc, s);
      break;
    case ReflexRule::kDasgupta2015:
      AccumulateDasgupta2015(p, rf, fc, s);
      break;
    case ReflexRule::kAuto:
      assert(false && "the controller resolves auto");
      break;
  }
}

}  // namespace

void StepReflexes(const ReflexParams& reflex, const GapParams& gap, const ClimbParams& climb,
                  BackboneMode mode, ReflexRule rule, const std::array<double, kNumLegs>& rf,
                  const std::array<double, kNumLegs>& fc,
                  const std::array<double, kNumLegs>& ctr_premotor,
                  const std::array<double, 2>& front_range, ReflexState& state,
                  neural::LegAdaptation& out) {
  assert(rule != ReflexRule::kAuto);
  out = neural::LegAdaptation{};
  for (int i = 0; i < kNumLegs; ++i) {
    StepLeg(reflex, rule, rf[i], fc[i], ctr_premotor[i], state.legs[i]);
  }
  // both original rules share the original's offset mapping and elevator
  const bool an = rule == ReflexRule::kManoonpong2013 || rule == ReflexRule::kDasgupta2015;
  const bool pid = rule == ReflexRule::kDasgupta2015;

  if (mode == BackboneMode::kGap) {
    const auto& r0 = state.legs[kR0];
    const auto& l0 = state.legs[kL0];
    state.gap_signal = 0.5 * (r0.search_peak_prev + l0.search_peak_prev);
    double bj = 0;
    if (state.gap_signal > gap.threshold || state.gap_counter > 0) {
      ++state.gap_counter;
      if (state.gap_counter > gap.t_reset) {
        state.gap_counter = 0;
      } else if (state.gap_counter > gap.t_down) {
        bj = 0;
      } else if (state.gap_counter > gap.t_up) {
        bj = -gap.down_bj;
      } else {
        bj = std::min(gap.bj_gain * state.gap_signal, gap.bj_max);
      }
      for (Leg leg : {kR0, kL0}) {
        const double e = state.legs[leg].search_peak_prev;
        out.tc_offset_deg[leg] = std::min(gap.tc_gain * e, gap.tc_max);
        out.fti_offset_deg[leg] = std::min(gap.fti_gain * e, gap.fti_max);
      }
    }
    state.backbone_offset = bj;
    out.backbone = neural::kBackboneNormal + bj;
    return;  // searching and elevation are off while the backbone crosses gaps
  }

  for (int i = 0; i < kNumLegs; ++i) {
    auto& s = state.legs[i];
    const bool hind_leg = LegPosition(static_cast<Leg>(i)) == 2;
    const double hind = hind_leg ? (an ? reflex.an_hind_factor : reflex.hind_gain) : 1.0;
    if (!s.swing) {
      const double a = pid  ? s.search_prev / reflex.rc_prev_scale * s.search
                       : an ? s.search
                            : std::max(s.search - reflex.search_threshold, 0.0);
      const double ctr_gain = an ? reflex.an_ctr_gain : reflex.search_ctr_gain;
      const double fti_gain = an ? reflex.an_fti_gain : reflex.search_fti_gain;
      out.ctr_offset_deg[i] = hind * std::min(ctr_gain * a, reflex.search_ctr_max);
      out.fti_offset_deg[i] = hind * std::min(fti_gain * a, reflex.search_fti_max);
      // own addition (climb mode only): a middle or hind leg pushes the body up in the stance
      // after an elevated swing
      if (mode == BackboneMode::kClimb && s.elevating && LegPosition(static_cast<Leg>(i)) > 0) {
        out.ctr_offset_deg[i] += reflex.elevate_stance_ctr;
      }
    } else if (!an) {
      s.elevating = s.elevate > reflex.elevate_threshold ||
                    (reflex.elevate_memory && s.elevate_prev > reflex.elevate_threshold);
      if (s.elevating) {
        out.ctr_offset_deg[i] = -reflex.elevate_ctr;
        out.fti_offset_deg[i] = reflex.elevate_fti;
      }
    }
    if (an && s.elevate > reflex.an_elevate_threshold) {  // the original elevator, in any phase
      s.elevating = true;
      out.elevator[i] = true;
      out.ctr_offset_deg[i] = out.fti_offset_deg[i] = 0.0;
    } else if (an) {
      s.elevating = false;
    }
    // own addition (climb mode only): the elevated swing and the stance after it reach further
    if (mode == BackboneMode::kClimb && s.elevating) {
      const double k = LegPosition(static_cast<Leg>(i)) == 1 ? reflex.elevate_tc_middle : 1.0;
      out.tc_offset_deg[i] = k * reflex.elevate_tc;
    }
  }
  out.elevator_ctr_cmd = reflex.an_elevator_ctr_cmd;
  out.elevator_fti_cmd = reflex.an_elevator_fti_cmd;

  double bj = 0;
  if (mode == BackboneMode::kClimb) {
    const double range = std::max(front_range[0], front_range[1]);
    state.climb_n0 = climb.lowpass * state.climb_n0 + (1 - climb.lowpass) * range;
    const bool front_lost = fc[kR0] < 0.5 && fc[kL0] < 0.5 && state.climb_n0 < 0.1;
    state.climb_n4 =
        climb.lowpass * state.climb_n4 - (1 - climb.lowpass) * (front_lost ? 1.0 : 0.0);
    bj = std::min(climb.up_gain * state.climb_n0, climb.up_max) + climb.down_max * state.climb_n4;
  }
  state.backbone_offset = bj;
  out.backbone = neural::kBackboneNormal + bj;
}

}  // namespace sarnwalk::control
