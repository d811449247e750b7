// Figs. 6-8: one walk each with the SARN forward models (seed 1), its signals and frames.
//
// Fig. 6 (rough): the tick at which the robot leaves the patch (reaches the goal line 0.3 m
// beyond its border) and the accumulated errors on the patch against those on the flat floor
// after it (mean over legs and ticks of S + |E|; the walk goes on for kAfterRough s after leaving).
//
// Fig. 7 (two gaps, deep platforms): the first crossing of the gap controller
// (control/gap_crossing.h), read from its counter k: it starts where k = 1 (tilt up), turns down
// at k = t_up + 1 and returns to normal at k = t_down + 1; the second gap is where the gap signal
// rises above its threshold again once the body has passed the first gap.
//
// Fig. 8 (obstacle, stairs): success and the backbone's range of motion (degrees, 1 normalized
// = 45 deg) driven by the range sensors.
#include <algorithm>
#include <cmath>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/experiment/gap_width.h"
#include "sarnwalk/reproduce/figures.h"
#include "sarnwalk/reproduce/stats.h"
#include "sarnwalk/reproduce/walks.h"

namespace sarnwalk::reproduce {
namespace {

constexpr double kAfterRough = 15.0;   // s of flat walking recorded after leaving the patch
constexpr double kBackboneDeg = 45.0;  // deg per normalized backbone unit
constexpr double kPaperTick = 0.037;   // s, the paper's time step

double Param(const FigureWalk& w, const char* name) { return w.summary["course_params"][name]; }

// "<done> (seed 1, T s" for a success (T the traverse time), "failed (seed 1, <why>" otherwise; the
// caller closes the parenthesis.
std::string WalkOutcome(const experiment::TrialResult& r, const char* done) {
  return r.success ? Format("%s (seed 1, %.1f s", done, r.traverse_time_s)
                   : "failed (seed 1, " + experiment::FailureText(r);
}

std::vector<Panel> Rough(FigureContext& c) {
  experiment::TrialParams p = WalkParams(c, "rough", 300.0);
  const FigureWalk first = RunWalk(c, p, "fig6", "rough", false);
  const double dt = p.sim.control_period;
  const double leave = first.result.traverse_time_s;
  Panel cross, err;
  cross.id = "fig6-leave";
  cross.title = "leaving the rough patch";
  cross.paper =
      "with tetrapod gait the robot overcomes the rough terrain after about 4000 time "
      "steps and walks on on flat ground";
  err.id = "fig6-error";
  err.title = "accumulated errors on the patch and after it";
  err.paper =
      "on the rough surface the contact differs from the prediction and the errors "
      "accumulate between swing and stance; on the flat ground after it the accumulated "
      "error is zero, as the prediction matches the contact";
  if (!first.result.success) {
    cross.measured = "the robot did not leave the patch in 300 s (seed 1): " + first.result.reason;
    cross.reason = "no crossing to compare";
    err.measured = cross.measured;
    err.reason = cross.reason;
    return {cross, err};
  }
  p.stop_at_goal = false;
  p.duration = leave + kAfterRough;
  const FigureWalk w = RunWalk(c, p, "fig6", "rough", true);
  const long leave_tick = std::lround(leave / dt);
  double on = 0, off = 0;
  long n_on = 0, n_off = 0;
  for (const auto leg : kLegNames) {
    const auto s = SeriesColumn(w.result, "search_" + std::string(leg));
    const auto e = SeriesColumn(w.result, "elevate_" + std::string(leg));
    for (std::size_t t = 1; t < s.size(); ++t) {
      const double a = std::fabs(s[t]) + std::fabs(e[t]);
      if (static_cast<long>(t) < leave_tick) on += a, ++n_on;
      if (static_cast<long>(t) > leave_tick + std::lround(2.0 / dt)) off += a, ++n_off;
    }
  }
  on /= std::max(1L, n_on);
  off /= std::max(1L, n_off);
  cross.numbers = {
      {"leave_tick", leave_tick}, {"leave_time_s", leave}, {"paper_tick", 4000}, {"seed", 1}};
  cross.measured = Format(
      "left the patch (the goal line 0.3 m beyond its border) at tick %ld "
      "(%.1f s at %.4f s per tick); the paper: about 4000 ticks (%.0f s at "
      "%.3f s)",
      leave_tick, leave, dt, 4000 * kPaperTick, kPaperTick);
  const double ratio = leave_tick / 4000.0;
  cross.verdict = ratio >= 0.5 && ratio <= 1.5 ? Verdict::kReproduced : Verdict::kPartly;
  cross.reason = Format(
      "the robot leaves the patch; criterion for the time: within 50 %% of "
      "4000 ticks (%s). The patch is sarnwalk's rebuilding of the authors' "
      "terrain; one seed here, the counts over seeds are in the behaviours "
      "table",
      Holds(ratio >= 0.5 && ratio <= 1.5).c_str());
  err.numbers = {{"mean_abs_accumulators_on_patch", on},
                 {"mean_abs_accumulators_after", off},
                 {"ratio", on > 0 ? off / on : 0.0}};
  err.measured = Format(
      "mean S + |E| over legs: %.3f on the patch, %.3f on the flat floor from "
      "2 s after leaving (%.0f %%)",
      on, off, on > 0 ? 100 * off / on : 0.0);
  err.verdict = off <= 0.1 * on ? Verdict::kReproduced
                : off < on      ? Verdict::kPartly
                                : Verdict::kNotReproduced;
  err.reason = Format(
      "criterion: the accumulated error after leaving below 10 %% of that on "
      "the patch (%s)",
      Holds(off <= 0.1 * on).c_str());
  std::vector<Frame> frames;
  for (int k = 0; k < 4; ++k) {
    frames.push_back({(0.05 + 0.3 * k) * leave, std::to_string(k + 1) + ": on the patch"});
  }
  frames.push_back({leave + 0.6 * kAfterRough, "5: flat ground"});
  RenderWalk(c, p, "fig6", "rough", frames);
  cross.images = {"fig6/rough_frames.png"};
  err.images = {"fig6/fig6.png"};
  return {cross, err};
}

// the first crossing's events (ticks where the counter k becomes 1, t_up + 1, t_down + 1; -1 if
// never) and the second gap's: the first tick after the first crossing at which the body has
// passed the first gap and the gap signal G is above its threshold again (the front feet find no
// ground); the highest backbone angle (deg) over t_down ticks from each.
struct GapEvents {
  long up = -1, down = -1, normal = -1, second = -1;
  double max1_deg = NAN, max2_deg = NAN;
};

double MaxDeg(const std::vector<double>& bj, long from, long n) {
  double m = NAN;
  for (long t = from; from >= 0 && t < from + n && t < static_cast<long>(bj.size()); ++t) {
    m = std::isnan(m) ? kBackboneDeg * bj[t] : std::max(m, kBackboneDeg * bj[t]);
  }
  return m;
}

GapEvents FindGapEvents(const FigureWalk& w, const control::GapParams& gap, double gap1_far) {
  const auto k = SeriesColumn(w.result, "gap_counter");
  const auto g = SeriesColumn(w.result, "gap_signal");
  const auto x = SeriesColumn(w.result, "x");
  const auto bj = SeriesColumn(w.result, "angle_BJ");
  GapEvents e;
  for (long t = 1; t < static_cast<long>(k.size()); ++t) {
    if (e.up < 0 && k[t] == 1 && k[t - 1] == 0) e.up = t;
    if (e.up >= 0 && e.down < 0 && k[t] == gap.t_up + 1) e.down = t;
    if (e.up >= 0 && e.normal < 0 && k[t] == gap.t_down + 1) e.normal = t;
    const long after = e.normal >= 0 ? e.normal : e.up + gap.t_down;
    if (e.up >= 0 && e.second < 0 && t > after && x[t] > x[0] + gap1_far && g[t] > gap.threshold) {
      e.second = t;
    }
  }
  e.max1_deg = MaxDeg(bj, e.up, gap.t_down);
  e.max2_deg = MaxDeg(bj, e.second, gap.t_down);
  return e;
}

std::vector<Panel> Gap(FigureContext& c) {
  experiment::TrialParams p = WalkParams(c, "gap", 300.0);
  const FigureWalk w = RunWalk(c, p, "fig7", "gap", true);
  const double gap1_far = Param(w, "approach") + Param(w, "width");
  const GapEvents e = FindGapEvents(w, p.gap, gap1_far);
  const double normal_deg = kBackboneDeg * SeriesColumn(w.result, "angle_BJ")[1];
  Panel cross, timing;
  cross.id = "fig7-crossing";
  cross.title = "crossing the 15 cm and the 11 cm gap";
  cross.paper =
      "with the caterpillar gait the robot crosses a 15 cm gap and then an 11 cm gap; "
      "for the smaller gap the backbone rises less";
  // the backbone tilts at a gap when it rises more than 2 deg above its start position
  const bool tilts2 = e.max2_deg > normal_deg + 2.0;
  const bool smaller = tilts2 && e.max2_deg < e.max1_deg;
  cross.numbers = {{"success", w.result.success},
                   {"traverse_time_s", Num(w.result.traverse_time_s)},
                   {"height_m", Param(w, "height")},
                   {"max_backbone_deg_gap1", Num(e.max1_deg)},
                   {"max_backbone_deg_gap2", Num(e.max2_deg)},
                   {"backbone_start_deg", normal_deg}};
  cross.measured = Format(
      "%s, platforms %.2f m high); highest backbone angle %.1f deg at the first gap, %.1f deg "
      "at the second (%.1f at the start)",
      WalkOutcome(w.result, "crossed both gaps").c_str(), Param(w, "height"), e.max1_deg,
      e.max2_deg, normal_deg);
  cross.verdict = w.result.success && smaller ? Verdict::kReproduced
                  : w.result.success          ? Verdict::kPartly
                                              : Verdict::kNotReproduced;
  cross.reason = "criteria: both gaps crossed (" + Holds(w.result.success) +
                 "); the backbone tilts at the smaller gap too, less than at the first (" +
                 Holds(smaller) +
                 "). The counter of the gap controller counts only while the error is above "
                 "its threshold, as in the authors' controller, and restarts 200 counts after "
                 "a crossing began; if those counts are not used up, the second gap starts no "
                 "tilt of its own. The counts over seeds, the control condition and the widest "
                 "gap crossed are in the behaviours table and `experiment gap-width`";
  timing.id = "fig7-timing";
  timing.title = "backbone timing";
  timing.paper =
      "the backbone tilts up step by step at about 680-850 ticks, is moved down at "
      "about 850, back to normal (-2 deg) at about 900; the second gap at about 2100";
  const long up = e.down - e.up, down = e.normal - e.down;
  const long interval = e.second >= 0 ? e.second - e.up : -1;
  timing.numbers = {{"up_tick", e.up},
                    {"down_tick", e.down},
                    {"normal_tick", e.normal},
                    {"second_gap_tick", e.second},
                    {"up_ticks", up},
                    {"down_ticks", down},
                    {"gap_to_gap_ticks", interval},
                    {"paper_up_ticks", 170},
                    {"paper_down_ticks", 50},
                    {"paper_gap_to_gap_ticks", 1420}};
  timing.measured = Format(
      "up at tick %ld, down at %ld, normal at %ld; the front feet lose ground at the second gap "
      "at %ld: up for %ld ticks (paper about 170), down for %ld (paper about 50), %ld ticks from "
      "gap to gap (paper about 1420)",
      e.up, e.down, e.normal, e.second, up, down, interval);
  const auto near = [](double v, double paper) { return v > 0.7 * paper && v < 1.3 * paper; };
  const int held = near(up, 170) + near(down, 50) + near(interval, 1420);
  timing.verdict = FromChecks(held, 3);
  timing.reason = Format(
      "criteria: each duration within 30 %% of the paper's (up %s, down %s, gap to gap %s). "
      "The durations are the gap controller's time-outs (t_up %d, t_down %d counts), which "
      "count only while the error is above its threshold; the paper's platforms and distances "
      "are not given, so the absolute ticks are not comparable",
      Holds(near(up, 170)).c_str(), Holds(near(down, 50)).c_str(),
      Holds(near(interval, 1420)).c_str(), p.gap.t_up, p.gap.t_down);
  const double dt = p.sim.control_period;
  std::vector<Frame> frames = {{std::max(0.0, (e.up - 60) * dt), "1: approach"},
                               {(e.up + 60) * dt, "2: backbone up"},
                               {(e.down + 10) * dt, "3: backbone down"},
                               {(e.normal + 60) * dt, "4: normal"}};
  if (e.second >= 0) frames.push_back({(e.second + 40) * dt, "5: second gap"});
  p.duration = std::max(p.duration, frames.back().time_s + 1.0);
  // the video (full mode): R0's prediction and contact, its accumulated error and the maximum of
  // the previous step, and the backbone angle, as the paper's supplementary videos
  const std::vector<std::string> plots =
      c.quick()
          ? std::vector<std::string>{}
          : std::vector<std::string>{"rf_R0+fc_R0", "search_R0+search_peak_prev_R0", "angle_BJ"};
  const std::string video = RenderWalk(c, p, "fig7", "gap", frames, plots, sim::kSideView);
  cross.images = {"fig7/gap_frames.png"};
  timing.images = {"fig7/fig7.png"};
  if (!video.empty()) cross.videos = {video};
  return {cross, timing};
}

Panel Climb(FigureContext& c, const std::string& course, const std::string& paper) {
  experiment::TrialParams p = WalkParams(c, course, 300.0);
  const FigureWalk w = RunWalk(c, p, "fig8", course, true);
  const auto bj = SeriesColumn(w.result, "angle_BJ");
  const double normal = kBackboneDeg * bj[1];
  double hi = -1e9, lo = 1e9;
  for (double v : bj) hi = std::max(hi, kBackboneDeg * v), lo = std::min(lo, kBackboneDeg * v);
  Panel panel;
  panel.id = "fig8-" + course;
  panel.title = course == "obstacle" ? "climbing the 15 cm obstacle" : "climbing the stairs";
  panel.paper = paper;
  panel.numbers = {{"success", w.result.success},
                   {"traverse_time_s", Num(w.result.traverse_time_s)},
                   {"backbone_max_deg", hi},
                   {"backbone_min_deg", lo},
                   {"backbone_start_deg", normal}};
  panel.measured = Format("%s); backbone between %.1f and %.1f deg (%.1f at the start)",
                          WalkOutcome(w.result, "climbed").c_str(), lo, hi, normal);
  const bool tilts = hi > normal + 5.0 && lo < normal - 2.0;
  panel.verdict = w.result.success && tilts ? Verdict::kReproduced
                  : w.result.success        ? Verdict::kPartly
                                            : Verdict::kNotReproduced;
  panel.reason = "criteria: the course climbed (" + Holds(w.result.success) +
                 "); the backbone tilts up by more than 5 deg and down by more than 2 deg (" +
                 Holds(tilts) +
                 "). One seed here; the counts over seeds are in the behaviours "
                 "table";
  const double end = w.result.success ? w.result.traverse_time_s : w.result.sim_time_s;
  std::vector<Frame> frames;
  for (int k = 0; k < 5; ++k) {
    frames.push_back({(0.1 + 0.2 * k) * end, std::to_string(k + 1)});
  }
  RenderWalk(c, p, "fig8", course, frames, {}, sim::kSideView);
  panel.images = {"fig8/" + course + "_frames.png", "fig8/" + course + ".png"};
  return panel;
}

// one control-condition walk over a single gap of `width` m (seed 1, 90 s, stopping at the goal):
// its frames (<name>_frames.csv) as the front, middle and hind feet pass the gap's middle and
// once across, and the fewest feet on the ground and the largest pitch while any foot is over it.
struct ControlGap {
  FigureWalk walk;
  int min_feet = kNumLegs;
  double max_pitch_deg = 0;
};

ControlGap ControlGapWalk(FigureContext& c, double width, const std::string& name) {
  experiment::TrialParams p = WalkParams(c, "gap", 90.0);
  p.forward_model = "none";
  p.models = nullptr;
  p.course_params = {"width=" + Format("%.2f", width), "width2=0"};
  ControlGap g;
  g.walk = RunWalk(c, p, "gap-width", name, true);
  const double edge = Param(g.walk, "approach"), half = 0.5 * experiment::kLegSpan;
  const auto x = SeriesColumn(g.walk.result, "x"), pitch = SeriesColumn(g.walk.result, "pitch");
  std::vector<std::vector<double>> feet;
  for (const auto leg : kLegNames) {
    feet.push_back(SeriesColumn(g.walk.result, "contact_" + std::string(leg)));
  }
  const double dt = p.sim.control_period;
  // body x at which the front, middle and hind feet are over the gap's middle, then across
  const double mid = edge + 0.5 * width;
  const std::vector<std::pair<double, std::string>> marks = {
      {mid - half, "1: front feet over the gap"},
      {mid, "2: middle feet over the gap"},
      {mid + half, "3: hind feet over the gap"},
      {edge + width + half + 0.1, "4: across"}};
  std::vector<Frame> frames;
  std::size_t next = 0;
  for (std::size_t t = 0; t < x.size(); ++t) {
    if (x[t] > edge - half && x[t] < edge + width + half) {
      int on = 0;
      for (const auto& f : feet) on += f[t] > 0.5;
      g.min_feet = std::min(g.min_feet, on);
      g.max_pitch_deg = std::max(g.max_pitch_deg, std::fabs(pitch[t]) * 180.0 / M_PI);
    }
    if (next < marks.size() && x[t] >= marks[next].first) {
      frames.push_back({t * dt, marks[next++].second});
    }
  }
  if (next < marks.size()) {  // did not get there: the last tick, with what ended the walk
    frames.push_back({(x.size() - 1) * dt, Format("%zu: end (%s)", frames.size() + 1,
                                                  g.walk.result.fell ? "fell" : "stopped")});
  }
  // from the right side and above: the gap is a dark band across the path under the feet
  constexpr sim::CameraView kGapView{0.9, 90.0, -30.0, 0.0};
  RenderWalk(c, p, "gap-width", name, frames, {}, kGapView);
  return g;
}

}  // namespace

Panel GapControlWalks(FigureContext& c, double wide) {
  const ControlGap narrow = ControlGapWalk(c, 0.15, "control_0.15");
  const ControlGap broad = ControlGapWalk(c, wide, Format("control_%.2f", wide));
  Panel p;
  p.id = "gap-width-control";
  p.title = "why the control condition crosses the paper's gap";
  p.paper =
      "without the forward models the robot cannot cross the 15 cm gap: the front legs step "
      "into it, and the reservoir-driven backbone control is what gets it across";
  const auto describe = [](const ControlGap& g, double width) {
    return Format(
        "%.2f m: %s, at least %d feet on the ground and pitch at most %.1f deg while a "
        "foot is over the gap",
        width,
        g.walk.result.success ? "crossed"
                              : ("failed: " + experiment::FailureText(g.walk.result)).c_str(),
        g.min_feet, g.max_pitch_deg);
  };
  p.measured = "no forward model, seed 1, caterpillar gait: " + describe(narrow, 0.15) + "; " +
               describe(broad, wide) +
               Format(
                   ". The trunk is %.2f m long and the front and hind feet stand %.2f m apart, "
                   "%.2f m from pair to pair: over a gap narrower than that only one pair of "
                   "feet is above it at a time, the other two stand on its sides",
                   experiment::kTrunkLength, experiment::kLegSpan, 0.5 * experiment::kLegSpan);
  p.numbers = {{"narrow",
                {{"width_m", 0.15},
                 {"success", narrow.walk.result.success},
                 {"min_feet_on_ground", narrow.min_feet},
                 {"max_pitch_deg", narrow.max_pitch_deg}}},
               {"wide",
                {{"width_m", wide},
                 {"success", broad.walk.result.success},
                 {"min_feet_on_ground", broad.min_feet},
                 {"max_pitch_deg", broad.max_pitch_deg}}}};
  const bool fails = !narrow.walk.result.success;
  p.verdict = fails ? Verdict::kReproduced : Verdict::kNotReproduced;
  p.reason = "criteria: the control condition fails the 15 cm gap (" + Holds(fails) +
             "). The frames show the robot's own geometry at work: the failing width is the "
             "one where a pair of feet steps into the gap with no support ahead";
  p.images = {"gap-width/control_0.15_frames.png",
              Format("gap-width/control_%.2f_frames.png", wide)};
  return p;
}

std::vector<Panel> RoughFigure(FigureContext& c) { return Rough(c); }
std::vector<Panel> GapFigure(FigureContext& c) { return Gap(c); }

std::vector<Panel> ClimbFigure(FigureContext& c) {
  return {Climb(c, "obstacle",
                "with the wave gait the robot detects the 15 cm obstacle with its range "
                "sensors, tilts the backbone up and back, moves it down when the front feet "
                "lose contact, and surmounts the obstacle (86 % of its leg length)"),
          Climb(c, "stairs",
                "with the wave gait and the reactive backbone control the robot climbs a flight "
                "of stairs")};
}

}  // namespace sarnwalk::reproduce
