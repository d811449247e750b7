#pragma once
// Searching, elevation and backbone-joint control driven by the forward models' prediction error
// (Dasgupta et al. 2015 section 4.2, eq. 8, Figs. 6-8; Manoonpong et al. 2013; Goldschmidt et al.
// 2014; the three rules of the original controllers are written out in full below).
//
// Per leg and tick, with the forward model's expected contact RF and the real contact FC (both in
// [0, 1], 1 = ground contact) and the leg's phase read from its efference copy (stance while the
// CTr premotor signal is -1, swing otherwise):
//
//   Delta(t) = RF(t) - FC(t)                                               (eq. 8)
//   S(t) = S(t-1) + max( Delta(t) - d0, 0)   in stance   (searching neuron, linear, self-weight 1)
//   E(t) = E(t-1) + max(-Delta(t) - d0, 0)   in swing    (elevation neuron, linear, self-weight 1)
//   both reset to 0 at the start of every swing; S_prev = max of S over the previous stance.
//   d0 is a dead band that keeps the small prediction error of normal walking from accumulating.
//   Defaults measured on flat ground with the SARN models (after the pre-roll, adaptive_controller.h):
//   d0 = 0.5 keeps S <= 1.4 and E <= 0.7 per stance/swing in all three gaits (single-tick contact
//   timing mismatches at the phase changes), so theta_s = 2 and theta_e = 1 keep flat walking silent.
//
// Leg actions (deg, into neural::LegAdaptation):
//   searching (stance):  CTr offset = min(g_ctr max(S - theta_s, 0), max_ctr),
//                        FTi offset = min(g_fti max(S - theta_s, 0), max_fti)
//                        (hind legs x hind_gain): the leg is pushed down and the tibia extended until
//                        the foot finds ground; theta_s (own addition) is a threshold like the
//                        elevation neuron's;
//   elevation (swing):   while E > theta_e, CTr offset = -elevate_ctr (leg lifted higher) and FTi
//                        offset = +elevate_fti (tibia extended to reach over the obstacle);
//                        with elevate_memory (own addition, after the original controller's use of
//                        the previous step), the same for the whole swing after a swing whose final
//                        E exceeded theta_e: a swing lasts only ~8-18 ticks and E crosses theta_e
//                        in its last ticks when the foot hits a face, too late to act in that swing.
//                        elevate_fti 60 deg: measured on the stairs (150 s, seed 1): 1.45 m with the
//                        SARN models against 0.29 m for the control condition; 20 deg: 0.30 m.
//   stance lift (own addition, backbone mode climb only): in the stance after an elevated swing (one in which the elevation
//                        above acted) a middle or hind leg adds CTr offset + elevate_stance_ctr
//                        (pushed down), so the rear body rises over the edge its legs just stepped
//                        onto; without it the rear body stuck with its bottom-front corner on the
//                        last riser of the stairs (400 s: 2.25 m). elevate_stance_ctr 25 deg,
//                        measured on the stairs (400 s, start distance 0.5 ... 0.7 m, 9 runs): 7 of 9
//                        reach the goal (0 of 9 without; 20 deg: 7, 30 deg: 8, 15 deg: 6). Only in
//                        climb mode: on rough ground (backbone none, seed 1, 150 s) it cut the
//                        distance from 1.52 m to 0.61 m.
//   swing reach (own addition, backbone mode climb only): while a leg elevates and in the stance
//                        after that swing, its TC range reaches elevate_tc deg further forward
//                        (the forward limit only, like the gap crossing's front-leg reach; middle
//                        legs x elevate_tc_middle), so a foot that hit the face is put down well on
//                        top instead of on the edge, and the next stance is a longer pull. Without
//                        it the front feet landed on the very edge of a 0.15 m step and slipped off
//                        when the backbone relaxed. Measured (`sarnwalk run obstacle|stairs
//                        --controller adaptive --duration 300|400 --seed 1..10`, SARN models):
//                          elevate_tc            0      25    35    40    50    40, middle x 0.5
//                          obstacle 0.15 m       0/10   0/10  6/10  10/10 10/10 10/10
//                          obstacle 0.10 m       8/10   6/10  -     6/10  6/10  9/10
//                          stairs                7/10   -     -     9/10  -     6/10
//                        control condition 0/10 at 0.15 and 0.10 m with 40. Reach for the front
//                        legs only, or front and middle, or front and hind: 0.15 m 0 of 5-10. At
//                        0.10 m the failures lie with the rear body on the edge and the middle
//                        legs reaching into the air in front of the face.
//
// Gap crossing (backbone, paper Fig. 7; reference 6.2): G = mean S_prev of the two front legs.
//   while G > theta_gap a counter k counts ticks; the backbone tilts up by k_bj G (normalized), and
//   the front legs reach further (TC forward limit + k_tc S_prev, FTi + k_fti_gap S_prev);
//   time-outs: k > t_up -> tilt down (-down_bj), k > t_down -> back to normal, k > t_reset -> k = 0.
//   Searching and elevation are off in this mode (as in the original gap controller).
//
// Three rules turn Delta into S and E (`rule`; "auto", the default, = `rule_sarn` for the SARN
// models, default dead-band, and `rule_adaptive_neuron` for the adaptive-neuron models, default
// manoonpong2013):
//   dead-band (for the SARN models, above): the raw contact, a dead band d0, a threshold theta_s.
//     Silent on flat ground, unlike the two original rules below (Behaviour tests, flat walking).
//   manoonpong2013 (for the adaptive-neuron models: the rule of the controller they come from,
//   Manoonpong et al. 2013, its controller's `switchon_less_reflexes` path),
//   in the original's units e = f - o_f in [-2, 2], f the low-passed foot signal:
//     f(t) = a (1 - 2 FC(t)) + (1 - a) f(t-1),  a = an_foot_filter = 0.2 (the model's own
//     preprocessing, forward_model::LowPassFootSignal)
//     e(t) = 2 (RF(t) - (1 - f(t)) / 2)          (= f - o_f with RF = (1 - o_f) / 2)
//     S(t) = S(t-1) + |e(t)| in stance, reset at the start of swing (no dead band, no threshold)
//     CTr offset = an_ctr_gain S = 115/230 deg per unit, FTi offset = an_fti_gain S = 110/230,
//     hind legs x an_hind_factor = 230/270 (the original's max_c_offset + 40); capped at
//     search_ctr_max / search_fti_max like the other rule (the original had only the joint range)
//     E(t) = E(t-1) + |e(t)| while e < 0, E = 0 while e > 0 and at the start of swing;
//     while E > an_elevate_threshold = 0.7 (the simulation value) the original elevator acts: CTr
//     command an_elevator_ctr_cmd = 1 (the leg fully up), FTi command an_elevator_fti_cmd = 0.8,
//     TC frozen at its previous command (neural::LegAdaptation::elevator); no elevation memory.
//     With the filter's lag E passes 0.7 after nearly every lift-off (the foot signal still says
//     "contact" once the model says "swing"), so this elevator acts in most swings on flat ground.
//   dasgupta2015 (the error path of the authors' reservoir controller for this paper, P-ONE
//   `option_fmodel = 6`), in the same units:
//     f(t) as above; p(t) = a (1 - 2 RF(t)) + (1 - a) p(t-1): the prediction through the same
//     low-pass (the authors' ESN learned f itself; sarnwalk's SARN predicts the contact, eq. 8, so
//     the filter is applied to its prediction), e = f - p = 2 LP(Delta)
//     ebar(t) = l ebar(t-1) + (1 - l) e(t),  l = rc_error_lowpass = 0.95
//     stance, |ebar| > rc_search_threshold = 0.45:  I += |ebar|,
//            A = kp |ebar| + ki I + kd (ebar(t) - ebar(t-1)),  A <= rc_search_max = 500,
//            kp = 10 + exp(11 MI), ki = kd = 0.5 + exp(11 MI) (MI of the gait in use);
//     stance, |ebar| <= 0.45: A = 0 (I kept);  A_last = A every stance tick;
//     swing: A_prev = A_last (the value at the end of the previous stance), A = I = 0;
//     offsets (stance): CTr = (A_prev / rc_prev_scale) A an_ctr_gain, FTi likewise with
//     an_fti_gain, hind legs x an_hind_factor (the original's mapping, shared with manoonpong2013;
//     rc_prev_scale = max_scale = 100), capped at search_ctr_max / search_fti_max;
//     E: in swing E += |ebar| while ebar < rc_elevate_below = 0.35, else E = 0; E = 0 in stance;
//     E > an_elevate_threshold = 0.7 -> the original elevator (as manoonpong2013).
//     With the SARN models on flat ground its searching is silent but its elevator is not: small
//     |ebar| summed over a swing passes 0.7 in 0-5 % of the ticks per leg (tetrapod, seed 1, 60 s:
//     R0 1, R1 43, R2 10, L0 47, L1 82, L2 25 of 1614; 2.94 m walked instead of 2.89 m). In gap
//     mode the crossing reads the peak of A (other units than S: GapParams would need new values).
//   The stance/swing test is the same for all rules (the CTr efference copy at -1 = stance; the
//   originals reset at m_C > -0.7 or on a falling CTr signal).
//
// Climbing (reactive backbone control after Goldschmidt et al. 2014; reference 6.3):
//   n0(t) = lp n0(t-1) + (1 - lp) max(US_right, US_left)     (range sensors, 1 = near)
//   n1 = 1 if both front feet have lost contact (FC < 0.5) and n0 < 0.1, else 0
//   n4(t) = lp n4(t-1) - (1 - lp) n1                         (drives the front down after foot loss)
//   backbone = normal + min(k_up n0, up_max) + down_max n4
#include <array>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/neural/motor_mapping.h"

namespace sarnwalk::control {

enum class BackboneMode : int { kNone, kGap, kClimb, kCount };
inline constexpr std::array<std::string_view, 3> kBackboneModeNames = {"none", "gap", "climb"};

// how Delta accumulates (above); kAuto is resolved by the controller from its forward models.
enum class ReflexRule : int { kAuto, kDeadBand, kManoonpong2013, kDasgupta2015 };
inline constexpr std::array<std::string_view, 4> kReflexRuleNames = {"auto", "dead-band",
                                                                     "manoonpong2013",
                                                                     "dasgupta2015"};

struct ReflexParams {
  std::string rule = "auto";     // auto, dead-band, manoonpong2013, dasgupta2015 (above)
  std::string rule_sarn = "dead-band";                 // the rule `auto` gives the SARN models
  std::string rule_adaptive_neuron = "manoonpong2013";  // ... and the adaptive-neuron models
  double dead_band = 0.5;        // d0, error below it does not accumulate
  // searching gains and limits; the rough course has stronger ones (experiment/trial.h)
  double search_ctr_gain = 1.0;  // g_ctr, deg per unit of S
  double search_fti_gain = 1.0;  // g_fti, deg per unit of S
  double search_ctr_max = 30.0;  // deg, largest CTr searching offset
  double search_fti_max = 40.0;  // deg, largest FTi searching offset
  double hind_gain = 0.7;        // factor on the hind legs' searching offsets
  double search_threshold = 2.0; // theta_s, S above it starts the searching offsets
  double elevate_threshold = 1.0;  // theta_e, E above it lifts the leg
  double elevate_ctr = 20.0;     // deg the CTr range is raised while elevating
  double elevate_fti = 60.0;     // deg the tibia is extended while elevating
  bool elevate_memory = true;    // own addition: E_prev > theta_e lifts the whole next swing
  double elevate_stance_ctr = 25.0;  // own addition: deg CTr push (+ = down) of middle/hind legs in
                                    // the stance after an elevated swing
  double elevate_tc = 40.0;      // own addition (climb mode): deg added to the forward limit of
                                 // the TC range of a leg while it elevates and in the stance after
  double elevate_tc_middle = 1.0;  // factor on elevate_tc for the middle legs
  // backbone mode: none, gap, climb; not a configuration key of its own: a trial sets it from its
  // `backbone` parameter (auto = the course's default, experiment/trial.h)
  std::string backbone = "none";
  // posture (reference 5.2 `lift_body_up`, applied by the adaptive controller in both conditions,
  // with and without forward models, from the first tick): constant offsets on every leg's CTr and
  // FTi range, + = leg down / tibia extended, like the searching offsets.
  double stance_ctr = 0.0;       // deg
  double stance_fti = 0.0;       // deg
  // own addition (not in the paper): the locomotion network and the forward models run this many
  // ticks at Reset() before the first command (the robot stands while its CPG and reservoirs
  // settle), in both conditions; without it the reservoirs' start transient (prediction MSE > 1
  // for ~400 ticks) fills the accumulators on flat ground.
  int preroll_ticks = 600;       // ticks
  // the manoonpong2013 rule (above)
  double an_foot_filter = 0.2;         // a, weight of the new contact in the low-passed foot signal
  double an_ctr_gain = 115.0 / 230.0;  // deg CTr per unit of S (|e| units)
  double an_fti_gain = 110.0 / 230.0;  // deg FTi per unit of S
  double an_hind_factor = 230.0 / 270.0;
  double an_elevate_threshold = 0.7;   // E above it lifts the leg
  double an_elevator_ctr_cmd = 1.0;    // normalized CTr command of the elevator
  double an_elevator_fti_cmd = 0.8;    // normalized FTi command of the elevator
  // the dasgupta2015 rule (above)
  double rc_error_lowpass = 0.95;      // l, weight of the old value in ebar
  double rc_search_threshold = 0.45;   // |ebar| above it drives A
  double rc_search_max = 500.0;        // largest A
  double rc_prev_scale = 100.0;        // A_prev / this scales the offsets (max_scale)
  double rc_elevate_below = 0.35;      // ebar below it accumulates into E in swing
  // not a configuration key: the CPG's MI, set by the controller from its gait (PID gains)
  double mi = 0.06;

  template <class V>
  void Visit(V& v) {
    v("rule", rule, {.doc = "how the prediction error accumulates (auto: the forward model's own, "
                            "rule_sarn or rule_adaptive_neuron)",
                     .choices = {"auto", "dead-band", "manoonpong2013", "dasgupta2015"}});
    v("rule_sarn", rule_sarn, {.doc = "the rule of the SARN models under rule = auto",
                               .choices = {"dead-band", "manoonpong2013", "dasgupta2015"}});
    v("rule_adaptive_neuron", rule_adaptive_neuron,
      {.doc = "the rule of the adaptive-neuron models under rule = auto",
       .choices = {"dead-band", "manoonpong2013", "dasgupta2015"}});
    v("dead_band", dead_band, {.lo = 0.0, .hi = 1.0, .doc = "error below it does not accumulate"});
    v("search_ctr_gain", search_ctr_gain, {.unit = "deg", .lo = 0.0, .hi = 100.0,
                                           .doc = "CTr searching offset per unit accumulated error"});
    v("search_fti_gain", search_fti_gain, {.unit = "deg", .lo = 0.0, .hi = 100.0,
                                           .doc = "FTi searching offset per unit accumulated error"});
    v("search_ctr_max", search_ctr_max, {.unit = "deg", .lo = 0.0, .hi = 90.0,
                                         .doc = "largest CTr searching offset"});
    v("search_fti_max", search_fti_max, {.unit = "deg", .lo = 0.0, .hi = 110.0,
                                         .doc = "largest FTi searching offset"});
    v("search_threshold", search_threshold, {.lo = 0.0, .hi = 1000.0,
                                             .doc = "accumulated stance error that starts searching"});
    v("hind_gain", hind_gain, {.lo = 0.0, .hi = 2.0, .doc = "factor on the hind legs' offsets"});
    v("elevate_threshold", elevate_threshold, {.lo = 0.0, .hi = 1000.0,
                                               .doc = "accumulated swing error that lifts the leg"});
    v("elevate_ctr", elevate_ctr, {.unit = "deg", .lo = 0.0, .hi = 90.0,
                                   .doc = "CTr lift while elevating"});
    v("elevate_fti", elevate_fti, {.unit = "deg", .lo = 0.0, .hi = 110.0,
                                   .doc = "FTi extension while elevating"});
    v("elevate_memory", elevate_memory, {.doc = "own addition: a swing whose E crossed the threshold "
                                         "lifts the leg for the whole next swing"});
    v("elevate_stance_ctr", elevate_stance_ctr, {.unit = "deg", .lo = 0.0, .hi = 45.0,
                                 .doc = "own addition: CTr push (+ = down) of the middle and hind legs "
                                 "in the stance after an elevated swing (backbone climb only)"});
    v("elevate_tc", elevate_tc, {.unit = "deg", .lo = 0.0, .hi = 90.0,
                                 .doc = "own addition: TC forward reach of a leg in an elevated "
                                        "swing and the stance after it (backbone climb only)"});
    v("elevate_tc_middle", elevate_tc_middle,
      {.lo = 0.0, .hi = 2.0, .doc = "factor on elevate_tc for the middle legs"});
    v("stance_ctr", stance_ctr, {.unit = "deg", .lo = -30.0, .hi = 45.0,
                                 .doc = "constant CTr offset of every leg (+ = down, lift_body_up)"});
    v("preroll_ticks", preroll_ticks, {.unit = "ticks", .lo = 0, .hi = 100000,
                                       .doc = "network and forward-model ticks before the first command"});
    v("stance_fti", stance_fti, {.unit = "deg", .lo = -30.0, .hi = 60.0,
                                 .doc = "constant FTi offset of every leg (+ = extended)"});
    v("an_foot_filter", an_foot_filter,
      {.lo = 0.0, .hi = 1.0, .lo_open = true,
       .doc = "manoonpong2013: low-pass weight of the new contact"});
    v("an_ctr_gain", an_ctr_gain,
      {.unit = "deg", .lo = 0.0, .hi = 100.0,
       .doc = "manoonpong2013: CTr offset per unit accumulated |e|"});
    v("an_fti_gain", an_fti_gain,
      {.unit = "deg", .lo = 0.0, .hi = 100.0,
       .doc = "manoonpong2013: FTi offset per unit accumulated |e|"});
    v("an_hind_factor", an_hind_factor,
      {.lo = 0.0, .hi = 2.0, .doc = "manoonpong2013: factor on the hind legs' offsets"});
    v("an_elevate_threshold", an_elevate_threshold,
      {.lo = 0.0, .hi = 1000.0,
       .doc = "manoonpong2013: accumulated |e| of early contact that lifts the leg"});
    v("an_elevator_ctr_cmd", an_elevator_ctr_cmd,
      {.lo = -1.0, .hi = 1.0, .doc = "manoonpong2013: CTr command of the elevator (1 = fully up)"});
    v("an_elevator_fti_cmd", an_elevator_fti_cmd,
      {.lo = -1.0, .hi = 1.0, .doc = "manoonpong2013: FTi command of the elevator"});
    v("rc_error_lowpass", rc_error_lowpass,
      {.lo = 0.0, .hi = 1.0, .hi_open = true, .doc = "dasgupta2015: low-pass factor of the error"});
    v("rc_search_threshold", rc_search_threshold,
      {.lo = 0.0, .hi = 2.0, .doc = "dasgupta2015: |low-passed error| that drives searching"});
    v("rc_search_max", rc_search_max,
      {.lo = 0.0, .hi = 1e6, .doc = "dasgupta2015: largest searching value A"});
    v("rc_prev_scale", rc_prev_scale,
      {.lo = 0.0, .hi = 1e6, .lo_open = true,
       .doc = "dasgupta2015: the previous step's A is divided by it to scale the offsets"});
    v("rc_elevate_below", rc_elevate_below,
      {.lo = -2.0, .hi = 2.0,
       .doc = "dasgupta2015: low-passed error below it accumulates in swing"});
  }
};

struct GapParams {
  double threshold = 3.0;   // theta_gap, front-leg S_prev that starts a crossing
  double bj_gain = 0.03;    // k_bj, normalized backbone tilt per unit of G
  double bj_max = 0.6;      // largest upward tilt, normalized (27 deg)
  double down_bj = 0.1;     // tilt down after t_up, normalized
  int t_up = 80;            // ticks of tilting up before the time-out
  int t_down = 100;         // ticks until the backbone returns to normal
  int t_reset = 200;        // ticks until the counter restarts
  double tc_gain = 1.0;     // deg of extra TC reach per unit S_prev (front legs)
  double tc_max = 20.0;     // deg, largest extra TC reach
  double fti_gain = 1.5;    // deg of tibia extension per unit S_prev (front legs)
  double fti_max = 40.0;    // deg

  template <class V>
  void Visit(V& v) {
    v("threshold", threshold, {.lo = 0.0, .hi = 1000.0, .doc = "front-leg error that starts a crossing"});
    v("bj_gain", bj_gain, {.lo = 0.0, .hi = 1.0, .doc = "backbone tilt per unit error (normalized)"});
    v("bj_max", bj_max, {.lo = 0.0, .hi = 1.0, .doc = "largest upward tilt (normalized, 1 = 45 deg)"});
    v("down_bj", down_bj, {.lo = 0.0, .hi = 1.0, .doc = "downward tilt after the up time-out"});
    v("t_up", t_up, {.unit = "ticks", .lo = 1, .hi = 100000, .doc = "up time-out"});
    v("t_down", t_down, {.unit = "ticks", .lo = 1, .hi = 100000, .doc = "down time-out"});
    v("t_reset", t_reset, {.unit = "ticks", .lo = 1, .hi = 100000, .doc = "counter restart"});
    v("tc_gain", tc_gain, {.unit = "deg", .lo = 0.0, .hi = 100.0, .doc = "extra TC reach per unit error"});
    v("tc_max", tc_max, {.unit = "deg", .lo = 0.0, .hi = 90.0, .doc = "largest extra TC reach"});
    v("fti_gain", fti_gain, {.unit = "deg", .lo = 0.0, .hi = 100.0, .doc = "tibia extension per unit error"});
    v("fti_max", fti_max, {.unit = "deg", .lo = 0.0, .hi = 110.0, .doc = "largest tibia extension"});
  }
};

struct ClimbParams {
  double lowpass = 0.9;    // lp, low-pass factor of the range and foot-loss neurons
  double up_gain = 1.5;    // k_up, normalized tilt per unit of n0
  double up_max = 0.5;     // largest upward tilt, normalized
  double down_max = 0.4;   // tilt down at full foot loss, normalized

  template <class V>
  void Visit(V& v) {
    v("lowpass", lowpass, {.lo = 0.0, .hi = 1.0, .hi_open = true, .doc = "low-pass factor"});
    v("up_gain", up_gain, {.lo = 0.0, .hi = 10.0, .doc = "tilt per unit range signal (normalized)"});
    v("up_max", up_max, {.lo = 0.0, .hi = 1.0, .doc = "largest upward tilt (normalized)"});
    v("down_max", down_max, {.lo = 0.0, .hi = 1.0, .doc = "downward tilt after front-foot loss"});
  }
};

// the accumulators of one leg.
struct LegReflexState {
  bool swing = false;     // phase of the last tick
  double delta = 0;       // Delta(t), eq. 8
  double search = 0;      // S(t)
  double elevate = 0;     // E(t)
  double search_peak = 0;       // max of S over the current stance
  double search_peak_prev = 0;  // max of S over the previous stance
  double elevate_prev = 0;      // E at the end of the previous swing (own addition)
  bool elevating = false;       // elevation acted in the current/last swing (own addition)
  double foot_signal = -1;      // f, the low-passed foot signal (manoonpong2013; -1 = contact)
  double predicted_signal = -1; // p, the low-passed prediction (dasgupta2015)
  double error_lp = 0;          // ebar (dasgupta2015)
  double error_sum = 0;         // I, sum of |ebar| over the stance (dasgupta2015)
  double search_prev = 0;       // S at the last tick of the previous stance (dasgupta2015: A_prev)
};

struct ReflexState {
  std::array<LegReflexState, kNumLegs> legs;
  int gap_counter = 0;    // k, ticks since the crossing started
  double gap_signal = 0;  // G
  double climb_n0 = 0, climb_n4 = 0;
  double backbone_offset = 0;  // normalized, added to the normal position
};

// one tick: updates the accumulators of every leg from predictions `rf`, contacts `fc` and the
// efference copies `ctr_premotor` of the tick they belong to; writes the adaptation for the next
// network step.
// `rule` must not be kAuto.
void StepReflexes(const ReflexParams& reflex, const GapParams& gap, const ClimbParams& climb,
                  BackboneMode mode, ReflexRule rule, const std::array<double, kNumLegs>& rf,
                  const std::array<double, kNumLegs>& fc,
                  const std::array<double, kNumLegs>& ctr_premotor,
                  const std::array<double, 2>& front_range, ReflexState& state,
                  neural::LegAdaptation& out);

BackboneMode ParseBackboneMode(std::string_view name);
// throws UserError for a name not in kReflexRuleNames.
ReflexRule ParseReflexRule(std::string_view name);

}  // namespace sarnwalk::control
