#include "sarnwalk/sim/terrain_probe.h"

#include <limits>

#include "sarnwalk/sim/model_loader.h"

namespace sarnwalk::sim {

std::string TerrainOnlyXml(const CourseWorld& world) {
  return "<mujoco model=\"terrain\">\n  <asset>\n" + world.asset_xml + "  </asset>\n" +
         "  <worldbody>\n" + world.worldbody_xml + "  </worldbody>\n</mujoco>\n";
}

UniqueMjModel CompileTerrain(const CourseWorld& world) {
  UniqueMjModel model(LoadModelXml(TerrainOnlyXml(world)));
  WriteHeightfields(model.get(), world);
  return model;
}

double SurfaceHeight(const mjModel* model, const mjData* data, double x, double y) {
  constexpr double kTop = 10.0;
  const mjtNum pnt[3] = {x, y, kTop};
  const mjtNum vec[3] = {0, 0, -1};
  int geom = -1;
  const mjtNum dist = mj_ray(model, data, pnt, vec, nullptr, 1, -1, &geom, nullptr);
  if (dist < 0) return -std::numeric_limits<double>::infinity();
  return kTop - dist;
}

}  // namespace sarnwalk::sim
