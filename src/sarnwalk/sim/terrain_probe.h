#pragma once
// Probing a course's terrain without the robot: compile the world alone and cast vertical rays
// (mj_ray) to read the surface height. Used by the course tests and by trial metrics.
#include <mujoco/mujoco.h>

#include <string>

#include "sarnwalk/sim/simulation.h"
#include "sarnwalk/sim/world.h"

namespace sarnwalk::sim {

// the full MJCF text of the course world alone (no robot).
std::string TerrainOnlyXml(const CourseWorld& world);

// compiles a course world without the robot; throws UserError with MuJoCo's message on failure.
UniqueMjModel CompileTerrain(const CourseWorld& world);

// height (m) of the highest static surface under (x, y), probed by a ray cast down from z = 10 m;
// -inf if nothing is hit. `data` must belong to `model` (after mj_forward).
double SurfaceHeight(const mjModel* model, const mjData* data, double x, double y);

}  // namespace sarnwalk::sim
