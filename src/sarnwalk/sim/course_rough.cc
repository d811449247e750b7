// rough: seeded undulating terrain in the style of the rough6 terrain of the original LPZRobots
// simulation of AMOS II (a 128 x 128 height image): rough6-style plateaus (plateaus.h: four
// levels of `max_height` in plateaus about `plateau` across, 0.5 m there) on a grid of `cell`
// (7.87 cm there). As in the original rough-terrain simulation (a 3 x 3 m terrain centred on the
// robot), the patch is a square of side `size` centred on the start, and a trial succeeds when the
// robot leaves it onto the flat floor around it, on any side (CourseWorld::exit_half_size), at
// least `goal_after` beyond the patch's border; the goal line ahead is at the same distance. The
// robot starts standing on a plateau: the first plateau seed is at the start, and the vertices
// within `start_pad` of it take its level. The patch's border vertices are at 0 (ramps down to the
// floor).
#include <cstdint>
#include <string>
#include <utility>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/plateaus.h"
#include "sarnwalk/sim/terrain.h"

namespace sarnwalk::sim {
namespace {

struct RoughParams {
  GroundParams ground;
  double max_height = 0.08;  // m, highest level
  double size = 3.0;         // m, side of the square patch centred on the start
  double cell = 0.0787;      // m, grid spacing of the heightfield
  double plateau = 0.5;      // m, typical plateau size
  double start_pad = 0.45;   // m, half-size of the start plateau
  double goal_after = 0.3;   // m, the goal lies this far beyond the patch's border

  PlateauSpec plateaus() const {
    return {.size_x = size, .size_y = size, .cell = cell, .plateau = plateau, .pad = start_pad};
  }
  void CheckTogether() const { CheckPlateauWork(plateaus()); }

  template <class V>
  void Visit(V& v) {
    ground.Visit(v);
    v("max_height", max_height,
      {.unit = "m", .lo = 0.0, .hi = 0.25, .doc = "height of the highest level"});
    v("size", size,
      {.unit = "m", .lo = 1.0, .hi = 20.0, .doc = "side of the square patch around the start"});
    v("cell", cell, {.unit = "m", .lo = 0.02, .hi = 0.5, .doc = "heightfield grid spacing"});
    v("plateau", plateau, {.unit = "m", .lo = 0.05, .hi = 5.0, .doc = "typical plateau size"});
    v("start_pad", start_pad,
      {.unit = "m", .lo = 0.0, .hi = 1.0, .doc = "half-size of the plateau the robot starts on"});
    v("goal_after", goal_after,
      {.unit = "m", .lo = 0.0, .hi = 10.0, .doc = "goal distance beyond the patch's border"});
  }
};

CourseWorld BuildRough(const RoughParams& p, std::uint64_t seed) {
  Rng rng(seed);
  // the robot starts at the centre, on the first plateau
  PlateauField plateaus = MakePlateauField("rough_field", p.plateaus(), rng);
  const int n = plateaus.field.ncol;
  CourseWorld w;
  w.asset_xml = TerrainAssets();
  w.worldbody_xml = FloorPlane(p.ground);
  if (p.max_height > 0.0) {
    w.heightfields.push_back(std::move(plateaus.field));
    w.asset_xml +=
        TerrainHeightfieldAsset("rough_field", n, n, 0.5 * p.size, 0.5 * p.size, p.max_height);
    w.worldbody_xml += TerrainHeightfield("rough", "rough_field", 0.0, 0.0, 0.0, p.ground);
  }
  w.ground_z = p.max_height * plateaus.centre_level;
  w.drop_allowance = w.ground_z;  // the floor at 0 is walkable ground
  w.region_end_x = 0.5 * p.size;
  w.goal_x = w.region_end_x + p.goal_after;
  w.exit_half_size = w.goal_x;
  return w;
}

}  // namespace

std::unique_ptr<Course> MakeRoughCourse() {
  return std::make_unique<ParamCourse<RoughParams>>(
      "rough",
      "seeded undulating plateaus (rough6 style) up to `max_height` in a square of `size` around "
      "the start; leave it onto flat ground",
      &BuildRough);
}

}  // namespace sarnwalk::sim
