#pragma once
// Probing a course's terrain without the robot, for the course and elasticity tests: compile the
// world alone and cast vertical rays (mj_ray) to read the surface height.
#include <mujoco/mujoco.h>

#include <limits>
#include <string>

#include "sarnwalk/sim/model_loader.h"
#include "sarnwalk/sim/simulation.h"
#include "sarnwalk/sim/world.h"

namespace sarnwalk::sim {

// the full MJCF text of the course world alone (no robot).
inline std::string TerrainOnlyXml(const CourseWorld& world) {
  return "<mujoco model=\"terrain\">\n  <asset>\n" + world.asset_xml + "  </asset>\n" +
         "  <worldbody>\n" + world.worldbody_xml + "  </worldbody>\n</mujoco>\n";
}

// compiles a course world without the robot; throws UserError with MuJoCo's message on failure.
inline UniqueMjModel CompileTerrain(const CourseWorld& world) {
  UniqueMjModel model(LoadModelXml(TerrainOnlyXml(world)));
  WriteHeightfields(model.get(), world);
  return model;
}

// height (m) of the highest static surface under (x, y), probed by a ray cast down from z = 10 m;
// -inf if nothing is hit. `data` must belong to `model` (after mj_forward).
inline double SurfaceHeight(const mjModel* model, const mjData* data, double x, double y) {
  constexpr double kTop = 10.0;
  const mjtNum pnt[3] = {x, y, kTop};
  const mjtNum vec[3] = {0, 0, -1};
  int geom = -1;
  const mjtNum dist = mj_ray(model, data, pnt, vec, nullptr, 1, -1, &geom, nullptr);
  if (dist < 0) return -std::numeric_limits<double>::infinity();
  return kTop - dist;
}

}  // namespace sarnwalk::sim
