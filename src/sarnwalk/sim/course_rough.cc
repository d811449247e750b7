// rough: a seeded random field of square blocks on a grid of `cell` over `length` x `width`, each
// block at one of `levels` heights evenly spaced in [0, max_height] (like the 4-level rough6
// terrain of the original simulation, reference robot-model.md section 6), then flat ground.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/terrain.h"

namespace sarnwalk::sim {
namespace {

struct RoughParams {
  GroundParams ground;
  double max_height = 0.08;  // m, highest block
  double length = 2.0;       // m, rough patch along x
  double width = 1.6;        // m, rough patch across y
  double cell = 0.15;        // m, block side
  int levels = 4;            // distinct heights 0, max/(levels-1), ..., max
  double approach = 0.5;     // m, flat ground from the start to the rough patch
  double goal_after = 0.3;   // m, goal line beyond the end of the rough patch

  template <class V>
  void Visit(V& v) {
    ground.Visit(v);
    v("max_height", max_height,
      {.unit = "m", .lo = 0.0, .hi = 0.25, .doc = "height of the highest blocks"});
    v("length", length, {.unit = "m", .lo = 0.2, .hi = 20.0, .doc = "rough patch length"});
    v("width", width, {.unit = "m", .lo = 0.4, .hi = 10.0, .doc = "rough patch width"});
    v("cell", cell, {.unit = "m", .lo = 0.03, .hi = 1.0, .doc = "block side"});
    v("levels", levels,
      {.unit = "", .lo = 2, .hi = 32, .doc = "number of height levels (incl. 0)"});
    v("approach", approach,
      {.unit = "m", .lo = 0.3, .hi = 10.0, .doc = "flat ground before the rough patch"});
    v("goal_after", goal_after,
      {.unit = "m", .lo = 0.0, .hi = 10.0, .doc = "goal line beyond the rough patch"});
  }
};

CourseWorld BuildRough(const RoughParams& p, std::uint64_t seed) {
  Rng rng(seed);
  const int nx = std::max(1, static_cast<int>(p.length / p.cell + 0.5));
  const int ny = std::max(1, static_cast<int>(p.width / p.cell + 0.5));
  const double dx = p.length / nx, dy = p.width / ny;
  CourseWorld w;
  w.asset_xml = TerrainAssets();
  w.worldbody_xml = FloorPlane(p.ground);
  std::vector<int> level(static_cast<size_t>(nx));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      level[i] = static_cast<int>(rng.NextU64() % static_cast<std::uint64_t>(p.levels));
    }
    const double y0 = -0.5 * p.width + j * dy;
    // runs of equal level along x become one box
    for (int i = 0; i < nx;) {
      int k = i;
      while (k + 1 < nx && level[k + 1] == level[i]) ++k;
      const double h = p.max_height * level[i] / (p.levels - 1);
      if (level[i] > 0 && h > 0.0) {
        w.worldbody_xml +=
            TerrainBox("rough_" + std::to_string(j) + "_" + std::to_string(i), p.approach + i * dx,
                       p.approach + (k + 1) * dx, y0, y0 + dy, 0.0, h, p.ground);
      }
      i = k + 1;
    }
  }
  w.ground_z = 0.0;
  w.region_end_x = p.approach + p.length;
  w.goal_x = w.region_end_x + p.goal_after;
  return w;
}

}  // namespace

std::unique_ptr<Course> MakeRoughCourse() {
  return std::make_unique<ParamCourse<RoughParams>>(
      "rough", "seeded random blocks up to `max_height` over `length`, then flat", &BuildRough);
}

}  // namespace sarnwalk::sim
