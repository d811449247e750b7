// obstacle: a step of `height` across the path, `distance` ahead of the start; the robot must climb
// onto it (the goal line is on top of the step).
#include <algorithm>

#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/terrain.h"

namespace sarnwalk::sim {
namespace {

struct ObstacleParams {
  GroundParams ground;
  double height = 0.15;     // m, step height
  double distance = 0.6;    // m, start to the step face
  double depth = 1.5;       // m, length of the step top along x
  double width = 4.0;       // m, across the path (wide: the robot may turn at a face)
  double goal_after = 0.5;  // m, goal line beyond the step face

  template <class V>
  void Visit(V& v) {
    ground.Visit(v);
    v("height", height, {.unit = "m", .lo = 0.01, .hi = 0.5, .doc = "step height"});
    v("distance", distance, {.unit = "m", .lo = 0.3, .hi = 10.0, .doc = "start to the step face"});
    v("depth", depth, {.unit = "m", .lo = 0.6, .hi = 20.0, .doc = "length of the step top"});
    v("width", width, {.unit = "m", .lo = 0.5, .hi = 20.0, .doc = "extent across the path"});
    v("goal_after", goal_after,
      {.unit = "m", .lo = 0.0, .hi = 10.0, .doc = "goal line beyond the step face"});
  }
};

CourseWorld BuildObstacle(const ObstacleParams& p, std::uint64_t /*seed*/) {
  CourseWorld w;
  w.asset_xml = TerrainAssets();
  w.worldbody_xml =
      FloorPlane(p.ground) + TerrainBox("obstacle_step", p.distance, p.distance + p.depth,
                                        -0.5 * p.width, 0.5 * p.width, 0.0, p.height, p.ground);
  w.ground_z = 0.0;
  w.region_end_x = p.distance;
  w.goal_x = p.distance + std::min(p.goal_after, p.depth);
  // on top: the rear-body centre walks about kWalkingBodyZ above the ground; halfway up the
  // climb is the threshold, so walking round the end of the step to the goal line does not count
  w.goal_min_z = kWalkingBodyZ + 0.5 * p.height;
  return w;
}

}  // namespace

std::unique_ptr<Course> MakeObstacleCourse() {
  return std::make_unique<ParamCourse<ObstacleParams>>(
      "obstacle", "a step of `height` to climb onto", &BuildObstacle);
}

}  // namespace sarnwalk::sim
