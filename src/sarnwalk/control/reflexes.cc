#include "sarnwalk/control/reflexes.h"

#include <algorithm>
#include <cmath>

#include "sarnwalk/common/error.h"

namespace sarnwalk::control {

BackboneMode ParseBackboneMode(std::string_view name) {
  for (size_t i = 0; i < kBackboneModeNames.size(); ++i) {
    if (kBackboneModeNames[i] == name) return static_cast<BackboneMode>(i);
  }
  throw UserError("unknown backbone mode '" + std::string(name) + "'; valid: none, gap, climb");
}

namespace {

void StepLeg(const ReflexParams& p, double rf, double fc, double ctr_premotor, LegReflexState& s) {
  const bool swing = ctr_premotor > -1.0;
  if (swing && !s.swing) {  // start of a swing: reset, remember the stance's peak
    s.search_peak_prev = s.search_peak;
    s.elevate_prev = s.elevate;  // own addition: E at the end of the previous swing
    s.search_peak = 0;
    s.search = 0;
    s.elevate = 0;
  }
  s.swing = swing;
  s.delta = rf - fc;
  if (swing) {
    s.elevate += std::max(-s.delta - p.dead_band, 0.0);
  } else {
    s.search += std::max(s.delta - p.dead_band, 0.0);
    s.search_peak = std::max(s.search_peak, s.search);
  }
}

}  // namespace

void StepReflexes(const ReflexParams& reflex, const GapParams& gap, const ClimbParams& climb,
                  BackboneMode mode, const std::array<double, kNumLegs>& rf,
                  const std::array<double, kNumLegs>& fc,
                  const std::array<double, kNumLegs>& ctr_premotor,
                  const std::array<double, 2>& front_range, ReflexState& state,
                  neural::LegAdaptation& out) {
  out = neural::LegAdaptation{};
  for (int i = 0; i < kNumLegs; ++i) StepLeg(reflex, rf[i], fc[i], ctr_premotor[i], state.legs[i]);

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
    const double hind = LegPosition(static_cast<Leg>(i)) == 2 ? reflex.hind_gain : 1.0;
    if (!s.swing) {
      const double a = std::max(s.search - reflex.search_threshold, 0.0);
      out.ctr_offset_deg[i] = hind * std::min(reflex.search_ctr_gain * a, reflex.search_ctr_max);
      out.fti_offset_deg[i] = hind * std::min(reflex.search_fti_gain * a, reflex.search_fti_max);
      // own addition (climb mode only): a middle or hind leg pushes the body up in the stance
      // after an elevated swing
      if (mode == BackboneMode::kClimb && s.elevating && LegPosition(static_cast<Leg>(i)) > 0) {
        out.ctr_offset_deg[i] += reflex.elevate_stance_ctr;
      }
    } else {
      s.elevating = s.elevate > reflex.elevate_threshold ||
                     (reflex.elevate_memory && s.elevate_prev > reflex.elevate_threshold);
      if (s.elevating) {
        out.ctr_offset_deg[i] = -reflex.elevate_ctr;
        out.fti_offset_deg[i] = reflex.elevate_fti;
      }
    }
  }

  double bj = 0;
  if (mode == BackboneMode::kClimb) {
    const double range = std::max(front_range[0], front_range[1]);
    state.climb_n0 = climb.lowpass * state.climb_n0 + (1 - climb.lowpass) * range;
    const bool front_lost = fc[kR0] < 0.5 && fc[kL0] < 0.5 && state.climb_n0 < 0.1;
    state.climb_n4 = climb.lowpass * state.climb_n4 - (1 - climb.lowpass) * (front_lost ? 1.0 : 0.0);
    bj = std::min(climb.up_gain * state.climb_n0, climb.up_max) + climb.down_max * state.climb_n4;
  }
  state.backbone_offset = bj;
  out.backbone = neural::kBackboneNormal + bj;
}

}  // namespace sarnwalk::control
