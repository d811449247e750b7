#pragma once
// The terrain-state estimator of the autonomous controller (own addition, beyond the paper): from
// the six forward models' errors and the two front range sensors, which of four situations the
// robot is in, with hysteresis. docs/autonomous.md has the measurements behind the defaults.
//
// Per control tick of length dt, with Delta_i = RF_i - FC_i the prediction error of leg i (the
// reflexes' input, + = contact expected but not felt) and US_FR, US_FL the front range sensors
// (1 = near, 0 = nothing in range):
//
// clang-format off
//   R(t) = max(max(US_FR, US_FL), a_R R(t-1))                 range envelope,  a_R = e^(-dt/tau_R)
//   e(t) = a_e e(t-1) + (1 - a_e) mean_{all six} |Delta_i|    error level,     a_e = e^(-dt/tau_e)
//   l(t) = a_l l(t-1) + (1 - a_l) (mean_{R0,L0} max(Delta_i, 0) - mean_{R1,L1,R2,L2} |Delta_i|)
//                                                             front-foot loss, a_l = e^(-dt/tau_l)
// clang-format on
//
// l is the ground the front legs expect and do not find, less the error of the other four legs:
// at a gap only the front legs lose ground, on rough ground every leg errs.
//
// Evidence of a situation: step (an obstacle or a step ahead, or being on one) R >= step_on, or the
// body pitched nose-up by at least climb_pitch (climbing: the range sensors then point over the
// face, and the front legs, lifted onto it, lose the ground they expect, which would read as a
// gap); gap (ground lost under the front legs) l >= gap_on; rough e >= rough_on. Evidence counts
// once it has held for `confirm` s without a break (a single spike does not). The state is the
// first of step, gap, rough whose evidence counted within the last hold_<situation> s, else flat: a
// situation is entered as soon as its evidence counts and left hold_<situation> s after it last did
// (the hysteresis). Without forward models Delta is 0, so only step is ever seen. The pitch is the
// body's inclination sensor (ReflexInput::pitch, from SensorFrame::body_rpy[1], + = nose up).
#include <array>
#include <string>
#include <string_view>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/control/reflex_leg.h"

namespace sarnwalk::control {

// the situations, in the order of priority after flat (the state is the first one held).
enum class Terrain : int { kFlat, kStep, kGap, kRough, kCount };
inline constexpr std::array<std::string_view, 4> kTerrainNames = {"flat", "step", "gap", "rough"};

// the `terrain` section: the estimator's signals, thresholds and hold times.
struct TerrainParams {
  double range_tau = 2.0;     // s, tau_R
  double error_tau = 2.0;     // s, tau_e
  double loss_tau = 0.5;      // s, tau_l
  double step_on = 0.5;       // R threshold
  double climb_pitch = 0.15;  // rad, nose-up pitch that is climbing
  double gap_on = 0.15;       // l threshold
  double rough_on = 0.45;     // e threshold
  double confirm = 0.3;       // s
  double hold_step = 20.0;    // s
  double hold_gap = 3.0;      // s
  double hold_rough = 3.0;    // s

  template <class V>
  void Visit(V& v) {
    v("range_tau", range_tau,
      {.unit = "s",
       .lo = 0.0,
       .hi = 100.0,
       .lo_open = true,
       .doc = "decay of the range envelope R"});
    v("error_tau", error_tau,
      {.unit = "s",
       .lo = 0.0,
       .hi = 100.0,
       .lo_open = true,
       .doc = "low pass of the error level e"});
    v("loss_tau", loss_tau,
      {.unit = "s",
       .lo = 0.0,
       .hi = 100.0,
       .lo_open = true,
       .doc = "low pass of the front-foot loss l"});
    v("step_on", step_on,
      {.lo = 0.0, .hi = 1.0, .doc = "range envelope R at which an obstacle or step is ahead"});
    v("climb_pitch", climb_pitch,
      {.unit = "rad",
       .lo = 0.0,
       .hi = 1.6,
       .doc = "nose-up body pitch that counts as climbing (step)"});
    v("gap_on", gap_on,
      {.lo = 0.0, .hi = 1.0, .doc = "front-foot loss l at which the ground is lost ahead (gap)"});
    v("rough_on", rough_on,
      {.lo = 0.0, .hi = 1.0, .doc = "error level e at which the ground is rough"});
    v("confirm", confirm,
      {.unit = "s", .lo = 0.0, .hi = 100.0, .doc = "time evidence must hold before it counts"});
    v("hold_step", hold_step,
      {.unit = "s",
       .lo = 0.0,
       .hi = 1000.0,
       .doc = "the step state is held this long after its evidence"});
    v("hold_gap", hold_gap,
      {.unit = "s",
       .lo = 0.0,
       .hi = 1000.0,
       .doc = "the gap state is held this long after its evidence"});
    v("hold_rough", hold_rough,
      {.unit = "s",
       .lo = 0.0,
       .hi = 1000.0,
       .doc = "the rough state is held this long after its evidence"});
  }
};

class TerrainEstimator {
 public:
  TerrainEstimator() = default;
  // dt: the control period, s (> 0).
  TerrainEstimator(const TerrainParams& p, double dt);

  // back to flat, signals at 0.
  void Reset();
  // one tick from what the reflexes stepped on (RF, FC, the range sensors, the body pitch);
  // returns the state.
  Terrain Step(const ReflexInput& in);

  Terrain state() const { return state_; }
  double range_envelope() const { return range_; }  // R
  double error_level() const { return error_; }     // e
  double front_loss() const { return loss_; }       // l
  // whether a situation's evidence counts in this tick (flat: never).
  bool evidence(Terrain t) const { return counted_[static_cast<int>(t)]; }

 private:
  static constexpr int kKinds = static_cast<int>(Terrain::kCount);
  TerrainParams p_;
  double a_range_ = 0, a_error_ = 0, a_loss_ = 0;
  double hold_ticks_[kKinds] = {};
  double confirm_ticks_ = 0;
  double range_ = 0, error_ = 0, loss_ = 0;
  std::array<long, kKinds> run_{};    // ticks the evidence has held without a break
  std::array<long, kKinds> since_{};  // ticks since the evidence last counted
  std::array<bool, kKinds> counted_{};
  Terrain state_ = Terrain::kFlat;
};

}  // namespace sarnwalk::control
