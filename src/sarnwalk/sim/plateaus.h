#pragma once
// Rough6-style plateau terrain (after the rough6 height image of the original LPZRobots
// simulation of AMOS II): heightfield vertices on four levels, 0 / 0.29 / 0.51 / 1.0 of the
// highest, covering 38 / 9 / 29 / 24 % of the area, in irregular plateaus about `plateau` across.
//
// On a size_x x size_y rectangle centred on the origin:
//   - seed points, n_s = round(size_x size_y / plateau^2) (at least one), uniformly placed, each
//     with a level drawn by the shares above; the first seed is moved to the centre;
//   - a grid of n_x = max(3, round(size_x / cell) + 1) columns along x and n_y rows along y;
//   - each interior vertex takes the level of its nearest seed (a Voronoi partition), those within
//     `pad` of the centre (|x|, |y| <= pad) the first seed's; the border vertices are at 0, so the
//     field ramps down to the ground around it in one cell.
// MuJoCo triangulates between vertices: neighbouring plateaus meet in one-cell ramps.
#include <array>
#include <string>

#include "sarnwalk/common/rng.h"
#include "sarnwalk/sim/world.h"

namespace sarnwalk::sim {

// the levels (fractions of the highest) and their area shares.
inline constexpr std::array<double, 4> kPlateauLevels = {0.0, 0.29, 0.51, 1.0};
inline constexpr std::array<double, 4> kPlateauShares = {0.38, 0.09, 0.29, 0.24};

struct PlateauSpec {
  double size_x, size_y;  // m, the rectangle
  double cell;            // m, grid spacing
  double plateau;         // m, typical plateau size
  double pad = 0.0;       // m, half-size of the central square on the first seed's level
};

struct PlateauField {
  HeightfieldData field;  // levels as fractions in [0, 1]
  double centre_level;    // the first seed's level (the centre's), a fraction
};

// the field named `name`, drawn from `rng` (the seeds' positions and levels, in that order).
PlateauField MakePlateauField(const std::string& name, const PlateauSpec& spec, Rng& rng);

// making a field compares every interior vertex with every seed, about n_x n_y n_s comparisons:
// at most kMaxPlateauWork (about a second; the rough course's defaults need 5.5e4).
inline constexpr double kMaxPlateauWork = 1e9;
// throws UserError naming the sizes and the count if `spec` needs more than kMaxPlateauWork.
void CheckPlateauWork(const PlateauSpec& spec);

}  // namespace sarnwalk::sim
