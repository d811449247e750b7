// rough: seeded undulating terrain in the style of the rough6 terrain of the original LPZRobots
// simulation of AMOS II (a 128 x 128 height image): a heightfield on a grid of `cell` (7.87 cm
// there) whose vertices lie on four levels, 0 / 0.29 / 0.51 / 1.0 of `max_height`, covering
// 38 / 9 / 29 / 24 % of the area, in irregular plateaus about `plateau` across (0.5 m there).
// MuJoCo triangulates the heightfield between vertices, so neighbouring plateaus meet in one-cell
// ramps, as in the original trimesh. As in the original rough-terrain simulation (a 3 x 3 m
// terrain centred on the robot), the patch is a square of side `size` centred on the start, and a
// trial succeeds when the robot leaves it onto the flat floor around it, on any side
// (CourseWorld::exit_half_size), at least `goal_after` beyond the patch's border; the goal line
// ahead is at the same distance. The robot starts standing on a plateau: one seed is at the start,
// and the vertices within `start_pad` of it take its level. The patch's border vertices are at 0
// (ramps down to the floor).
//
// Plateaus: seed points are placed uniformly at random over the patch, one per plateau^2 of area,
// each with a level drawn by the shares above; every vertex takes the level of its nearest seed
// (a Voronoi partition).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/terrain.h"

namespace sarnwalk::sim {
namespace {

// the rough6 levels (fractions of max_height) and their area shares.
constexpr std::array<double, 4> kLevels = {0.0, 0.29, 0.51, 1.0};
constexpr std::array<double, 4> kShares = {0.38, 0.09, 0.29, 0.24};

struct RoughParams {
  GroundParams ground;
  double max_height = 0.08;  // m, highest level
  double size = 3.0;         // m, side of the square patch centred on the start
  double cell = 0.0787;      // m, grid spacing of the heightfield
  double plateau = 0.5;      // m, typical plateau size
  double start_pad = 0.45;   // m, half-size of the start plateau
  double goal_after = 0.3;   // m, the goal lies this far beyond the patch's border

  // building the terrain compares every vertex, (size / cell)^2, with every plateau seed,
  // (size / plateau)^2: at most kMaxWork comparisons (about a second; the defaults need 5.5e4).
  static constexpr double kMaxWork = 1e9;
  void CheckTogether() const {
    const double vertices = (size / cell + 1) * (size / cell + 1);
    const double seeds = size * size / (plateau * plateau);
    if (vertices * seeds > kMaxWork) {
      throw UserError("size " + FormatNumber(size) + ", cell " + FormatNumber(cell) +
                      " and plateau " + FormatNumber(plateau) + " make " +
                      FormatNumber(vertices * seeds) + " vertex-plateau comparisons, more than " +
                      FormatNumber(kMaxWork) + ": a larger cell or plateau, or a smaller size");
    }
  }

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

int DrawLevel(Rng& rng) {
  double u = rng.Uniform();
  for (size_t k = 0; k + 1 < kShares.size(); ++k) {
    if (u < kShares[k]) return static_cast<int>(k);
    u -= kShares[k];
  }
  return static_cast<int>(kShares.size()) - 1;
}

CourseWorld BuildRough(const RoughParams& p, std::uint64_t seed) {
  Rng rng(seed);
  const int n = std::max(3, static_cast<int>(p.size / p.cell + 0.5) + 1);  // vertices per side
  const int nseeds = std::max(1, static_cast<int>(p.size * p.size / (p.plateau * p.plateau) + 0.5));
  struct Seed {
    double x, y;
    int level;
  };
  // the first seed is the start plateau, under the robot
  std::vector<Seed> seeds(static_cast<size_t>(nseeds));
  for (auto& s : seeds) {
    s.x = rng.Uniform(-0.5 * p.size, 0.5 * p.size);
    s.y = rng.Uniform(-0.5 * p.size, 0.5 * p.size);
    s.level = DrawLevel(rng);
  }
  seeds[0].x = seeds[0].y = 0.0;
  const double start_level = kLevels[seeds[0].level];
  // vertex heights as fractions of max_height; rows run along y from -size/2 (MuJoCo's row 0),
  // columns along x; the robot starts at the centre
  HeightfieldData field{.name = "rough_field", .nrow = n, .ncol = n, .data = {}};
  std::vector<float>& z = field.data;
  z.assign(static_cast<size_t>(n * n), 0.0f);
  for (int r = 1; r + 1 < n; ++r) {
    for (int c = 1; c + 1 < n; ++c) {
      const double x = p.size * (static_cast<double>(c) / (n - 1) - 0.5);
      const double y = p.size * (static_cast<double>(r) / (n - 1) - 0.5);
      if (std::abs(x) <= p.start_pad && std::abs(y) <= p.start_pad) {
        z[r * n + c] = static_cast<float>(start_level);  // the robot starts on one plateau
        continue;
      }
      double best = std::numeric_limits<double>::infinity();
      int level = 0;
      for (const auto& s : seeds) {
        const double d = (s.x - x) * (s.x - x) + (s.y - y) * (s.y - y);
        if (d < best) best = d, level = s.level;
      }
      z[r * n + c] = static_cast<float>(kLevels[level]);
    }
  }
  CourseWorld w;
  w.asset_xml = TerrainAssets();
  w.worldbody_xml = FloorPlane(p.ground);
  if (p.max_height > 0.0) {
    w.heightfields.push_back(std::move(field));
    w.asset_xml +=
        TerrainHeightfieldAsset("rough_field", n, n, 0.5 * p.size, 0.5 * p.size, p.max_height);
    w.worldbody_xml += TerrainHeightfield("rough", "rough_field", 0.0, 0.0, p.ground);
  }
  w.ground_z = p.max_height * start_level;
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
