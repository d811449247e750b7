// flat: the floor plane, goal line `length` ahead of the start.
#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/terrain.h"

namespace sarnwalk::sim {
namespace {

struct FlatParams {
  GroundParams ground;
  double length = 2.0;  // m, start to goal line

  template <class V>
  void Visit(V& v) {
    ground.Visit(v);
    v("length", length,
      {.unit = "m",
       .lo = 0.0,
       .hi = 100.0,
       .lo_open = true,
       .doc = "distance from the start to the goal line"});
  }
};

CourseWorld BuildFlat(const FlatParams& p, std::uint64_t /*seed*/) {
  CourseWorld w;
  w.asset_xml = TerrainAssets();
  w.worldbody_xml = FloorPlane(p.ground);
  w.ground_z = 0.0;
  w.goal_x = p.length;
  w.region_end_x = p.length;
  return w;
}

}  // namespace

std::unique_ptr<Course> MakeFlatCourse() {
  return std::make_unique<ParamCourse<FlatParams>>("flat", "flat ground", &BuildFlat);
}

}  // namespace sarnwalk::sim
