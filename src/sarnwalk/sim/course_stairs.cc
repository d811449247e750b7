// stairs: `steps` steps of `riser` height and `tread` depth, the first `distance` ahead of the
// start, ending in a top landing (the original climbing demos: 0.08 m risers, 0.43 m treads).
#include <algorithm>

#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/terrain.h"

namespace sarnwalk::sim {
namespace {

struct StairsParams {
  GroundParams ground;
  double riser = 0.08;      // m, height of each step
  double tread = 0.43;      // m, depth of each step
  int steps = 5;            // number of steps
  double distance = 0.6;    // m, start to the first riser
  double landing = 1.5;     // m, top landing after the last riser
  double width = 4.0;       // m, across the path (wide: the robot may turn at a face)
  double goal_after = 0.5;  // m, goal line beyond the last riser

  template <class V>
  void Visit(V& v) {
    ground.Visit(v);
    v("riser", riser, {.unit = "m", .lo = 0.01, .hi = 0.3, .doc = "height of each step"});
    v("tread", tread, {.unit = "m", .lo = 0.05, .hi = 3.0, .doc = "depth of each step"});
    v("steps", steps, {.unit = "", .lo = 1, .hi = 40, .doc = "number of steps"});
    v("distance", distance,
      {.unit = "m", .lo = 0.3, .hi = 10.0, .doc = "start to the first riser"});
    v("landing", landing, {.unit = "m", .lo = 0.6, .hi = 20.0, .doc = "top landing length"});
    v("width", width, {.unit = "m", .lo = 0.5, .hi = 20.0, .doc = "extent across the path"});
    v("goal_after", goal_after,
      {.unit = "m", .lo = 0.0, .hi = 10.0, .doc = "goal line beyond the last riser"});
  }
};

CourseWorld BuildStairs(const StairsParams& p, std::uint64_t /*seed*/) {
  CourseWorld w;
  w.asset_xml = TerrainAssets();
  w.worldbody_xml = FloorPlane(p.ground);
  const double top_x = p.distance + (p.steps - 1) * p.tread;  // last riser
  const double end_x = top_x + p.landing;
  for (int i = 0; i < p.steps; ++i) {
    const double x0 = p.distance + i * p.tread;
    const double x1 = i + 1 < p.steps ? x0 + p.tread : end_x;
    w.worldbody_xml += TerrainBox("stairs_step" + std::to_string(i), x0, x1, -0.5 * p.width,
                                  0.5 * p.width, 0.0, (i + 1) * p.riser, p.ground);
  }
  w.ground_z = 0.0;
  w.region_end_x = top_x;
  w.goal_x = top_x + std::min(p.goal_after, p.landing);
  // on top: the rear-body centre walks about kWalkingBodyZ above the ground; half the height of
  // the stairs is the threshold, so walking round their end to the goal line does not count
  w.goal_min_z = kWalkingBodyZ + 0.5 * (p.steps * p.riser);
  return w;
}

}  // namespace

std::unique_ptr<Course> MakeStairsCourse() {
  return std::make_unique<ParamCourse<StairsParams>>(
      "stairs", "a staircase of `steps` steps with a top landing", &BuildStairs);
}

}  // namespace sarnwalk::sim
