// mixed: one strip of raised ground, `width` wide and `level` high (so that a gap in it is deep,
// as on the gap course), carrying four sections in a seeded order, each inside the range of its
// family (the generalization experiment's, docs/generalization.md):
//   rough     rough6-style plateaus (plateaus.h) `rough_length` long across the whole strip, the
//             highest level drawn from [rough_lo, rough_hi]
//   gap       a gap through the strip, its width drawn from [gap_lo, gap_hi]
//   obstacle  a block `obstacle_depth` long, its height drawn from [obstacle_lo, obstacle_hi]; the
//             strip goes on at its old level after it (the robot steps down)
//   stairs    `steps` steps of `tread`, the riser drawn from [riser_lo, riser_hi]; the strip goes
//             on at the top
// Along x from the start (x = 0): `approach` of flat strip, then each section followed by
// `stretch` of flat strip, the last by `landing`. The goal line is `goal_after` past the end of
// the last section, on the strip's final level; the strip is the only ground at that height, so a
// robot that leaves it falls (the fall rule) before it could reach the goal another way.
//
// `order` = "seeded" draws the order from the seed (every order equally likely); a comma list of
// the four names, each once, fixes it. The seed draws, from one stream: the order, then the four
// dimensions (uniformly in their ranges, in the order rough, gap, obstacle, stairs, whatever the
// section order), then the rough patch's plateaus. CourseWorld::sections lists the flat stretches
// and the sections with what was drawn.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/rng.h"
#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/plateaus.h"
#include "sarnwalk/sim/terrain.h"

namespace sarnwalk::sim {
namespace {

constexpr std::array<std::string_view, 4> kSectionKinds = {"rough", "gap", "obstacle", "stairs"};
constexpr double kBehind = 1.0;  // m, strip behind the start

struct MixedParams {
  GroundParams ground;
  std::string order = "seeded";
  double level = 0.40;        // m, strip top above the floor
  double width = 4.0;         // m, across the path
  double approach = 0.8;      // m, start to the first section
  double stretch = 0.8;       // m, flat strip between sections
  double landing = 1.5;       // m, flat strip after the last section
  double goal_after = 0.5;    // m, goal line past the end of the last section
  double rough_length = 1.5;  // m
  double rough_lo = 0.02;     // m, highest plateau level: range
  double rough_hi = 0.08;
  double cell = 0.0787;  // m, rough patch grid spacing
  double plateau = 0.5;  // m, typical plateau size
  double gap_lo = 0.08;  // m, gap width: range
  double gap_hi = 0.22;
  double obstacle_lo = 0.04;  // m, obstacle height: range
  double obstacle_hi = 0.10;
  double obstacle_depth = 1.0;  // m, block length along x
  double riser_lo = 0.04;       // m, stair riser: range
  double riser_hi = 0.08;
  double tread = 0.43;  // m
  int steps = 3;

  template <class V>
  void Visit(V& v) {
    ground.Visit(v);
    v("order", order,
      {.doc =
           "section order: seeded, or the four of rough, gap, obstacle, stairs comma-separated"});
    v("level", level, {.unit = "m", .lo = 0.2, .hi = 1.0, .doc = "strip height above the floor"});
    v("width", width, {.unit = "m", .lo = 0.5, .hi = 20.0, .doc = "strip width"});
    v("approach", approach,
      {.unit = "m", .lo = 0.3, .hi = 10.0, .doc = "start to the first section"});
    v("stretch", stretch,
      {.unit = "m", .lo = 0.3, .hi = 10.0, .doc = "flat strip between two sections"});
    v("landing", landing,
      {.unit = "m", .lo = 0.6, .hi = 20.0, .doc = "flat strip after the last section"});
    v("goal_after", goal_after,
      {.unit = "m", .lo = 0.0, .hi = 10.0, .doc = "goal line past the end of the last section"});
    v("rough_length", rough_length,
      {.unit = "m", .lo = 0.5, .hi = 10.0, .doc = "rough patch length"});
    v("rough_lo", rough_lo,
      {.unit = "m", .lo = 0.0, .hi = 0.25, .doc = "rough patch highest level: least"});
    v("rough_hi", rough_hi,
      {.unit = "m", .lo = 0.0, .hi = 0.25, .doc = "rough patch highest level: most"});
    v("cell", cell, {.unit = "m", .lo = 0.02, .hi = 0.5, .doc = "rough patch grid spacing"});
    v("plateau", plateau,
      {.unit = "m", .lo = 0.05, .hi = 5.0, .doc = "rough patch typical plateau size"});
    v("gap_lo", gap_lo, {.unit = "m", .lo = 0.01, .hi = 0.5, .doc = "gap width: least"});
    v("gap_hi", gap_hi, {.unit = "m", .lo = 0.01, .hi = 0.5, .doc = "gap width: most"});
    v("obstacle_lo", obstacle_lo,
      {.unit = "m", .lo = 0.01, .hi = 0.5, .doc = "obstacle height: least"});
    v("obstacle_hi", obstacle_hi,
      {.unit = "m", .lo = 0.01, .hi = 0.5, .doc = "obstacle height: most"});
    v("obstacle_depth", obstacle_depth,
      {.unit = "m", .lo = 0.6, .hi = 10.0, .doc = "obstacle length along the path"});
    v("riser_lo", riser_lo, {.unit = "m", .lo = 0.01, .hi = 0.3, .doc = "stair riser: least"});
    v("riser_hi", riser_hi, {.unit = "m", .lo = 0.01, .hi = 0.3, .doc = "stair riser: most"});
    v("tread", tread, {.unit = "m", .lo = 0.05, .hi = 3.0, .doc = "stair tread"});
    v("steps", steps, {.unit = "", .lo = 1, .hi = 20, .doc = "number of stairs"});
  }

  void CheckTogether() const {
    const struct {
      const char* name;
      double lo, hi;
    } ranges[] = {{"rough", rough_lo, rough_hi},
                  {"gap", gap_lo, gap_hi},
                  {"obstacle", obstacle_lo, obstacle_hi},
                  {"riser", riser_lo, riser_hi}};
    for (const auto& r : ranges) {
      if (r.lo > r.hi) {
        throw UserError(std::string(r.name) + "_lo " + FormatNumber(r.lo) + " is above " + r.name +
                        "_hi " + FormatNumber(r.hi) + ": the range is empty");
      }
    }
    if (order != "seeded") (void)ParseOrder(order);
    CheckPlateauWork(plateaus());
  }

  PlateauSpec plateaus() const {
    return {.size_x = rough_length, .size_y = width, .cell = cell, .plateau = plateau};
  }

  // the four kinds in the order of a comma list; throws UserError unless each is there once.
  static std::array<std::string_view, 4> ParseOrder(const std::string& text) {
    const std::string valid =
        "'seeded' or rough, gap, obstacle and stairs, each once, "
        "comma-separated (e.g. rough,gap,obstacle,stairs)";
    std::array<std::string_view, 4> out{};
    size_t n = 0, begin = 0;
    while (begin <= text.size()) {
      size_t end = text.find(',', begin);
      if (end == std::string::npos) end = text.size();
      const std::string_view name = std::string_view(text).substr(begin, end - begin);
      const auto kind = std::find(kSectionKinds.begin(), kSectionKinds.end(), name);
      if (kind == kSectionKinds.end() || n == out.size() ||
          std::find(out.begin(), out.begin() + n, name) != out.begin() + n) {
        throw UserError("order '" + text + "': expected " + valid);
      }
      out[n++] = *kind;
      begin = end + 1;
    }
    if (n != out.size()) throw UserError("order '" + text + "': expected " + valid);
    return out;
  }
};

// the section order: a uniformly drawn permutation (Fisher-Yates) or the given one.
std::array<std::string_view, 4> SectionOrder(const MixedParams& p, Rng& rng) {
  if (p.order != "seeded") return MixedParams::ParseOrder(p.order);
  std::array<std::string_view, 4> order = kSectionKinds;
  for (size_t i = order.size() - 1; i > 0; --i) {
    const auto j = static_cast<size_t>(rng.Uniform() * static_cast<double>(i + 1));
    std::swap(order[i], order[std::min(j, i)]);
  }
  return order;
}

CourseWorld BuildMixed(const MixedParams& p, std::uint64_t seed) {
  Rng rng(seed);
  const std::array<std::string_view, 4> order = SectionOrder(p, rng);
  const double rough_height = rng.Uniform(p.rough_lo, p.rough_hi);
  const double gap_width = rng.Uniform(p.gap_lo, p.gap_hi);
  const double obstacle_height = rng.Uniform(p.obstacle_lo, p.obstacle_hi);
  const double riser = rng.Uniform(p.riser_lo, p.riser_hi);

  CourseWorld w;
  w.asset_xml = TerrainAssets();
  w.worldbody_xml = FloorPlane(p.ground);
  const double y0 = -0.5 * p.width, y1 = 0.5 * p.width;
  int boxes = 0;
  // the strip from x0 to x1 at height top (a solid block down to the floor)
  const auto strip = [&](double x0, double x1, double top) {
    w.worldbody_xml +=
        TerrainBox("mixed_strip" + std::to_string(boxes++), x0, x1, y0, y1, 0.0, top, p.ground);
  };
  const auto flat = [&](double x0, double x1, double level) {
    strip(x0, x1, level);
    w.sections.push_back({.kind = "flat", .x0 = x0, .x1 = x1, .size = 0.0, .level = level});
  };

  double x = 0.0, level = p.level;
  strip(-kBehind, 0.0, level);
  flat(0.0, p.approach, level);
  x = p.approach;
  for (size_t i = 0; i < order.size(); ++i) {
    const std::string_view kind = order[i];
    const double x0 = x;
    double size = 0.0;
    if (kind == "rough") {
      size = rough_height;
      x += p.rough_length;
      strip(x0, x, level);
      if (size > 0.0) {
        PlateauField plateaus = MakePlateauField("mixed_rough_field", p.plateaus(), rng);
        w.asset_xml +=
            TerrainHeightfieldAsset("mixed_rough_field", plateaus.field.nrow, plateaus.field.ncol,
                                    0.5 * p.rough_length, 0.5 * p.width, size);
        w.worldbody_xml += TerrainHeightfield("mixed_rough", "mixed_rough_field", 0.5 * (x0 + x),
                                              0.0, level, p.ground);
        w.heightfields.push_back(std::move(plateaus.field));
      }
    } else if (kind == "gap") {
      size = gap_width;
      x += gap_width;  // no ground: down to the floor
    } else if (kind == "obstacle") {
      size = obstacle_height;
      x += p.obstacle_depth;
      strip(x0, x, level + obstacle_height);
    } else {  // stairs
      size = riser;
      for (int k = 0; k < p.steps; ++k, x += p.tread) {
        strip(x, x + p.tread, level + (k + 1) * riser);
      }
    }
    w.sections.push_back(
        {.kind = std::string(kind), .x0 = x0, .x1 = x, .size = size, .level = level});
    if (kind == "stairs") level += p.steps * riser;
    w.region_end_x = x;
    const double after = i + 1 < order.size() ? p.stretch : p.landing;
    flat(x, x + after, level);
    x += after;
  }
  w.ground_z = p.level;
  w.goal_x = w.region_end_x + std::min(p.goal_after, p.landing);
  w.goal_min_z = level;  // on the strip's final level
  return w;
}

}  // namespace

std::unique_ptr<Course> MakeMixedCourse() {
  return std::make_unique<ParamCourse<MixedParams>>(
      "mixed",
      "a raised strip with a rough patch, a gap, an obstacle and a short flight of stairs in a "
      "seeded order, each with seeded dimensions",
      &BuildMixed);
}

}  // namespace sarnwalk::sim
