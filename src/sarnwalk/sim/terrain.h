#pragma once
// MJCF text for course terrain: the floor plane, static boxes, heightfields and the shared
// materials.
// Every geom written here carries the ground contact of elasticity.h.
#include <string>

#include "sarnwalk/sim/course.h"

namespace sarnwalk::sim {

// textures and materials used by the terrain geoms ("course_floor", "course_block").
std::string TerrainAssets();

// the infinite floor plane z = 0.
std::string FloorPlane(const GroundParams& ground);

// a static box spanning x in [x0, x1], y in [y0, y1] and z in [bottom, top] (m).
std::string TerrainBox(const std::string& name, double x0, double x1, double y0, double y1,
                       double bottom, double top, const GroundParams& ground,
                       const char* material = "course_block");

// an <hfield> asset of nrow x ncol vertices (rows along y, columns along x) spanning +-half_x,
// +-half_y, heights up to `height` (m), on a 0.05 m solid base; its vertex data goes into
// CourseWorld::heightfields.
std::string TerrainHeightfieldAsset(const std::string& name, int nrow, int ncol, double half_x,
                                    double half_y, double height);

// a static heightfield geom of asset `hfield`, centred at (x, y), its zero level at height z (its
// solid base below).
std::string TerrainHeightfield(const std::string& name, const std::string& hfield, double x,
                               double y, double z, const GroundParams& ground,
                               const char* material = "course_block");

}  // namespace sarnwalk::sim
