// gap: platforms `height` high separated by a gap of `width`, then after a flat stretch an
// optional second gap of `width2`; the gap floor is the plane z = 0. The platforms are 0.40 m
// high, deeper than a leg reaches (the authors' simulation used 0.10 m blocks, on whose gap floor
// the pitched-down robot could push off): a robot that does not bridge the gap falls into it
// (the trial's fall rule, body drop > fall_drop) instead of walking out over the floor.
#include <algorithm>
#include <vector>

#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/terrain.h"

namespace sarnwalk::sim {
namespace {

struct GapParams {
  GroundParams ground;
  double width = 0.15;      // m, first gap (along x)
  double width2 = 0.11;     // m, second gap; 0 = none
  double height = 0.40;     // m, platform top above the gap floor
  double approach = 0.5;    // m, start to the first gap edge
  double stretch = 0.8;     // m, platform between the two gaps
  double landing = 1.5;     // m, platform after the last gap
  double goal_after = 0.5;  // m, goal line beyond the far edge of the last gap

  template <class V>
  void Visit(V& v) {
    ground.Visit(v);
    v("width", width, {.unit = "m", .lo = 0.0, .hi = 0.5, .doc = "width of the first gap"});
    v("width2", width2,
      {.unit = "m", .lo = 0.0, .hi = 0.5, .doc = "width of the second gap (0 = no second gap)"});
    v("height", height, {.unit = "m", .lo = 0.02, .hi = 0.5, .doc = "platform height"});
    v("approach", approach,
      {.unit = "m", .lo = 0.3, .hi = 10.0, .doc = "start to the first gap edge"});
    v("stretch", stretch,
      {.unit = "m", .lo = 0.3, .hi = 10.0, .doc = "flat platform between the two gaps"});
    v("landing", landing,
      {.unit = "m", .lo = 0.5, .hi = 20.0, .doc = "platform after the last gap"});
    v("goal_after", goal_after,
      {.unit = "m", .lo = 0.0, .hi = 10.0, .doc = "goal line beyond the far edge of the last gap"});
  }
};

constexpr double kHalfWidth = 1.0;  // m, platforms span y in [-1, 1]
constexpr double kBehind = 1.0;     // m, platform behind the start

CourseWorld BuildGap(const GapParams& p, std::uint64_t /*seed*/) {
  // platform segments [x0, x1] along x
  std::vector<std::pair<double, double>> platforms;
  double x = p.approach;
  platforms.push_back({-kBehind, x});
  double last_gap_end = x + p.width;
  x += p.width;
  if (p.width2 > 0.0) {
    platforms.push_back({x, x + p.stretch});
    x += p.stretch + p.width2;
    last_gap_end = x;
  }
  platforms.push_back({x, std::max(x + p.landing, last_gap_end + p.goal_after + 0.5)});

  CourseWorld w;
  w.asset_xml = TerrainAssets();
  w.worldbody_xml = FloorPlane(p.ground);
  for (size_t i = 0; i < platforms.size(); ++i) {
    w.worldbody_xml +=
        TerrainBox("gap_platform" + std::to_string(i), platforms[i].first, platforms[i].second,
                   -kHalfWidth, kHalfWidth, 0.0, p.height, p.ground);
  }
  w.ground_z = p.height;
  w.region_end_x = last_gap_end;
  w.goal_x = last_gap_end + p.goal_after;
  return w;
}

}  // namespace

std::unique_ptr<Course> MakeGapCourse() {
  return std::make_unique<ParamCourse<GapParams>>(
      "gap", "platforms 0.40 m high with a gap (and an optional second gap)", &BuildGap);
}

}  // namespace sarnwalk::sim
