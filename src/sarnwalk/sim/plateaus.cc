#include "sarnwalk/sim/plateaus.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sarnwalk/common/error.h"

namespace sarnwalk::sim {
namespace {

int DrawLevel(Rng& rng) {
  double u = rng.Uniform();
  for (size_t k = 0; k + 1 < kPlateauShares.size(); ++k) {
    if (u < kPlateauShares[k]) return static_cast<int>(k);
    u -= kPlateauShares[k];
  }
  return static_cast<int>(kPlateauShares.size()) - 1;
}

int Vertices(double size, double cell) {
  return std::max(3, static_cast<int>(size / cell + 0.5) + 1);
}

int Seeds(const PlateauSpec& spec) {
  return std::max(
      1, static_cast<int>(spec.size_x * spec.size_y / (spec.plateau * spec.plateau) + 0.5));
}

}  // namespace

void CheckPlateauWork(const PlateauSpec& spec) {
  // in doubles: the counts of a refused spec can pass the range of int
  const double vertices = (spec.size_x / spec.cell + 1) * (spec.size_y / spec.cell + 1);
  const double seeds = spec.size_x * spec.size_y / (spec.plateau * spec.plateau);
  if (vertices * seeds > kMaxPlateauWork) {
    throw UserError(
        "a rough patch of " + FormatNumber(spec.size_x) + " x " + FormatNumber(spec.size_y) +
        " m with cell " + FormatNumber(spec.cell) + " and plateau " + FormatNumber(spec.plateau) +
        " makes " + FormatNumber(vertices * seeds) + " vertex-plateau comparisons, more than " +
        FormatNumber(kMaxPlateauWork) + ": a larger cell or plateau, or a smaller patch");
  }
}

PlateauField MakePlateauField(const std::string& name, const PlateauSpec& spec, Rng& rng) {
  const int ncol = Vertices(spec.size_x, spec.cell);
  const int nrow = Vertices(spec.size_y, spec.cell);
  const int nseeds = Seeds(spec);
  struct Seed {
    double x, y;
    int level;
  };
  std::vector<Seed> seeds(static_cast<size_t>(nseeds));
  for (auto& s : seeds) {
    s.x = rng.Uniform(-0.5 * spec.size_x, 0.5 * spec.size_x);
    s.y = rng.Uniform(-0.5 * spec.size_y, 0.5 * spec.size_y);
    s.level = DrawLevel(rng);
  }
  seeds[0].x = seeds[0].y = 0.0;
  const double centre = kPlateauLevels[seeds[0].level];
  // rows run along y from -size_y/2 (MuJoCo's row 0), columns along x
  PlateauField out{.field = {.name = name, .nrow = nrow, .ncol = ncol, .data = {}},
                   .centre_level = centre};
  std::vector<float>& z = out.field.data;
  z.assign(static_cast<size_t>(nrow * ncol), 0.0f);
  for (int r = 1; r + 1 < nrow; ++r) {
    for (int c = 1; c + 1 < ncol; ++c) {
      const double x = spec.size_x * (static_cast<double>(c) / (ncol - 1) - 0.5);
      const double y = spec.size_y * (static_cast<double>(r) / (nrow - 1) - 0.5);
      if (std::abs(x) <= spec.pad && std::abs(y) <= spec.pad) {
        z[r * ncol + c] = static_cast<float>(centre);
        continue;
      }
      double best = std::numeric_limits<double>::infinity();
      int level = 0;
      for (const auto& s : seeds) {
        const double d = (s.x - x) * (s.x - x) + (s.y - y) * (s.y - y);
        if (d < best) best = d, level = s.level;
      }
      z[r * ncol + c] = static_cast<float>(kPlateauLevels[level]);
    }
  }
  return out;
}

}  // namespace sarnwalk::sim
