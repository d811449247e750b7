// Course geometry checked by vertical ray probes (mj_ray) onto the compiled world.
#include "sarnwalk/sim/course.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "sarnwalk/common/error.h"
#include "sim/terrain_probe.h"
#include "support/user_error.h"

namespace sarnwalk::sim {
namespace {

// a compiled course world with mjData, probed along lines.
struct Probe {
  explicit Probe(const CourseWorld& w) : model(CompileTerrain(w)), data(mj_makeData(model.get())) {
    mj_forward(model.get(), data.get());
  }
  double Height(double x, double y = 0.0) const {
    return SurfaceHeight(model.get(), data.get(), x, y);
  }
  // heights along y = 0 from x0 to x1 at step dx.
  std::vector<double> Line(double x0, double x1, double dx) const {
    std::vector<double> h;
    for (double x = x0; x <= x1; x += dx) h.push_back(Height(x));
    return h;
  }
  UniqueMjModel model;
  UniqueMjData data;
};

CourseWorld Build(const std::string& name, const std::vector<std::string>& params = {},
                  std::uint64_t seed = 1) {
  return MakeCourse(name, params)->Build(seed);
}

// intervals [x_begin, x_end) along y = 0 where the surface is below `z` (the gaps).
std::vector<std::pair<double, double>> LowIntervals(const Probe& p, double x0, double x1, double z,
                                                    double dx) {
  std::vector<std::pair<double, double>> out;
  bool in = false;
  double start = 0;
  for (double x = x0; x <= x1; x += dx) {
    const bool low = p.Height(x) < z;
    if (low && !in) start = x;
    if (!low && in) out.push_back({start, x});
    in = low;
  }
  return out;
}

constexpr double kDx = 0.001;  // m, probe spacing; widths are checked to 2 probe spacings

TEST(CourseRegistry, ListsEveryCourseOnceAndEachCompiles) {
  std::vector<std::string> names;
  for (const auto& entry : CourseRegistry()) {
    names.emplace_back(entry.name);
    auto course = entry.make();
    EXPECT_EQ(course->name(), entry.name);
    EXPECT_FALSE(course->doc().empty());
    const CourseWorld w = course->Build(7);
    EXPECT_GT(w.goal_x, w.start_x + 0.2) << entry.name;
    EXPECT_GE(w.goal_x, w.region_end_x) << entry.name;
    Probe p(w);
    EXPECT_NEAR(p.Height(w.start_x, w.start_y), w.ground_z, 1e-9) << entry.name;
    // every course has the common ground parameters
    auto fields = course->Fields();
    EXPECT_NO_THROW(FindField(fields, "elasticity"));
    EXPECT_NO_THROW(FindField(fields, "friction"));
  }
  EXPECT_THAT(names, ::testing::ElementsAre("flat", "gap", "rough", "obstacle", "stairs", "mixed"));
}

TEST(CourseRegistry, UnknownCourseListsTheValidOnes) {
  try {
    MakeCourse("swamp");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("swamp"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("flat, gap, rough, obstacle, stairs, mixed"));
  }
}

TEST(CourseRegistry, UnknownParameterListsTheCourseParameters) {
  try {
    MakeCourse("gap", {"wdth=0.2"});
    FAIL();
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("wdth"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("width, width2"));
  }
}

TEST(CourseRegistry, OutOfRangeValueNamesTheRange) {
  try {
    MakeCourse("gap", {"width=0.9"});
    FAIL();
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("width must be in [0, 0.5] m, got 0.9"));
  }
  EXPECT_THROW(MakeCourse("flat", {"elasticity=0.5"}), UserError);
  EXPECT_THROW(MakeCourse("stairs", {"steps=2.5"}), UserError);
}

TEST(FlatCourse, IsLevelAndGoalIsLength) {
  const CourseWorld w = Build("flat", {"length=3"});
  Probe p(w);
  for (double x = -1; x < 4; x += 0.25) EXPECT_NEAR(p.Height(x, 0.3), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.goal_x, 3.0);
}

TEST(GapCourse, DefaultHasTwoGapsOfTheStatedWidthsBetweenPlatforms40cmHigh) {
  const CourseWorld w = Build("gap");
  Probe p(w);
  EXPECT_NEAR(p.Height(0.0), 0.40, 1e-9);
  const auto gaps = LowIntervals(p, -0.5, 4.0, 0.05, kDx);
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_NEAR(gaps[0].second - gaps[0].first, 0.15, 2 * kDx);
  EXPECT_NEAR(gaps[1].second - gaps[1].first, 0.11, 2 * kDx);
  EXPECT_NEAR(gaps[0].first, 0.5, 2 * kDx);                   // approach
  EXPECT_NEAR(gaps[1].first - gaps[0].second, 0.8, 2 * kDx);  // stretch between the gaps
  // gap floor is the ground plane, platforms 0.40 m above it (deeper than a leg reaches)
  EXPECT_NEAR(p.Height(0.5 * (gaps[0].first + gaps[0].second)), 0.0, 1e-9);
  EXPECT_NEAR(p.Height(gaps[0].second + 0.1), 0.40, 1e-9);
  EXPECT_NEAR(p.Height(gaps[1].second + 0.1), 0.40, 1e-9);
  EXPECT_NEAR(w.region_end_x, gaps[1].second, 2 * kDx);
  EXPECT_GT(w.goal_x, w.region_end_x);
  EXPECT_NEAR(p.Height(w.goal_x + 0.3), 0.40, 1e-9);  // the landing continues past the goal
  EXPECT_DOUBLE_EQ(w.ground_z, 0.40);
}

TEST(GapCourse, Width2ZeroDisablesTheSecondGapAndWidthIsSettable) {
  const CourseWorld w = Build("gap", {"width=0.22", "width2=0", "height=0.12"});
  Probe p(w);
  const auto gaps = LowIntervals(p, -0.5, 4.0, 0.05, kDx);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_NEAR(gaps[0].second - gaps[0].first, 0.22, 2 * kDx);
  EXPECT_NEAR(p.Height(0.0), 0.12, 1e-9);
}

TEST(ObstacleCourse, StepOfTheStatedHeight) {
  for (double h : {0.15, 0.05}) {
    const CourseWorld w = Build("obstacle", {"height=" + std::to_string(h)});
    Probe p(w);
    EXPECT_NEAR(p.Height(0.6 - 0.01), 0.0, 1e-9);
    EXPECT_NEAR(p.Height(0.6 + 0.01), h, 1e-9);
    EXPECT_NEAR(p.Height(w.goal_x), h, 1e-9);  // the goal line is on the step
    // the goal counts on top of the step only, not beside it after walking round its end
    EXPECT_NEAR(p.Height(w.goal_x, 1.9), h, 1e-9);  // 4 m wide
    EXPECT_TRUE(ReachedGoal(w, w.goal_x, 0.0, h + kWalkingBodyZ));
    EXPECT_FALSE(ReachedGoal(w, w.goal_x, 2.5, kWalkingBodyZ));
  }
}

TEST(StairsCourse, CountsStepsAndRisers) {
  const CourseWorld w = Build("stairs", {"riser=0.06", "tread=0.3", "steps=4"});
  Probe p(w);
  const auto h = p.Line(-0.5, w.goal_x + 0.5, kDx);
  std::vector<double> rises;
  for (size_t i = 1; i < h.size(); ++i) {
    if (h[i] - h[i - 1] > 1e-6) rises.push_back(h[i] - h[i - 1]);
    EXPECT_GE(h[i], h[i - 1] - 1e-9);  // never goes down
  }
  ASSERT_EQ(rises.size(), 4u);
  for (double r : rises) EXPECT_NEAR(r, 0.06, 1e-9);
  EXPECT_NEAR(p.Height(0.6 + 0.3 * 1.5), 0.12, 1e-9);  // middle of the second tread
  EXPECT_NEAR(p.Height(w.goal_x), 0.24, 1e-9);         // goal on the top landing
  EXPECT_TRUE(ReachedGoal(w, w.goal_x, 0.0, 0.24 + kWalkingBodyZ));
  EXPECT_FALSE(ReachedGoal(w, w.goal_x, 0.0, 0.06 + kWalkingBodyZ));  // on the first step only
}

// the rough6 levels as fractions of max_height
constexpr double kRoughLevels[] = {0.0, 0.29, 0.51, 1.0};

int LevelIndex(double fraction) {
  for (int k = 0; k < 4; ++k) {
    if (std::abs(fraction - kRoughLevels[k]) < 1e-6) return k;
  }
  return -1;
}

TEST(RoughCourse, CompiledSurfaceFollowsTheVertexDataOnFourLevels) {
  const double max_h = 0.08, size = 3.0;
  const CourseWorld w = Build("rough", {}, 11);
  ASSERT_EQ(w.heightfields.size(), 1u);
  const HeightfieldData& f = w.heightfields[0];
  ASSERT_EQ(f.nrow, f.ncol);
  const int n = f.ncol;
  EXPECT_EQ(n, 39);  // 3 m at 7.87 cm
  const Probe p(w);
  const int id = mj_name2id(p.model.get(), mjOBJ_HFIELD, "rough_field");
  ASSERT_GE(id, 0);
  const double scale = p.model->hfield_size[4 * id + 2];
  double highest = 0;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double z = scale * f.data[r * n + c];
      ASSERT_GE(LevelIndex(z / max_h), 0) << "vertex " << r << ", " << c << " at " << z << " m";
      highest = std::max(highest, z);
      // the compiled surface at the vertex: columns along x, rows along y, from -size/2
      if ((r * n + c) % 7 == 0) {
        const double x = size * (static_cast<double>(c) / (n - 1) - 0.5);
        const double y = size * (static_cast<double>(r) / (n - 1) - 0.5);
        EXPECT_NEAR(p.Height(x, y), z, 1e-6) << "vertex " << r << ", " << c;
      }
      if (r == 0 || c == 0 || r == n - 1 || c == n - 1) {
        EXPECT_EQ(z, 0.0);  // the border at the floor
      }
    }
  }
  EXPECT_NEAR(highest, max_h, 1e-6);
  EXPECT_NEAR(p.Height(1.6, 0.0), 0.0, 1e-9);  // flat floor around the patch
  EXPECT_NEAR(p.Height(0.2, -1.7), 0.0, 1e-9);
}

TEST(RoughCourse, LevelsCoverTheRough6AreaShares) {
  // over 20 terrains, the share of interior vertices on each level is near 38 / 9 / 29 / 24 %
  double count[4] = {0, 0, 0, 0}, total = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const CourseWorld w = Build("rough", {}, seed);
    const HeightfieldData& f = w.heightfields.at(0);
    for (int r = 1; r + 1 < f.nrow; ++r) {
      for (int c = 1; c + 1 < f.ncol; ++c) {
        const int k = LevelIndex(f.data[r * f.ncol + c]);
        ASSERT_GE(k, 0);
        count[k] += 1;
        total += 1;
      }
    }
  }
  const double shares[4] = {0.38, 0.09, 0.29, 0.24};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(count[k] / total, shares[k], 0.08) << "level " << k;
}

TEST(RoughCourse, StartsOnAPlateauAndSucceedsOnLeavingThePatchOnAnySide) {
  const CourseWorld w = Build("rough", {}, 11);
  const Probe p(w);
  EXPECT_GE(LevelIndex(w.ground_z / 0.08), 0);
  EXPECT_DOUBLE_EQ(w.drop_allowance, w.ground_z);
  for (double x : {-0.36, 0.0, 0.36}) {  // one grid cell inside the pad
    for (double y : {-0.36, 0.0, 0.36}) EXPECT_NEAR(p.Height(x, y), w.ground_z, 1e-6);
  }
  EXPECT_DOUBLE_EQ(w.exit_half_size, 1.8);  // patch half-size 1.5 + goal_after 0.3
  EXPECT_DOUBLE_EQ(w.goal_x, 1.8);
  EXPECT_TRUE(ReachedGoal(w, 1.8, 0.0, 0.0));
  EXPECT_TRUE(ReachedGoal(w, 0.0, -1.8, 0.0));
  EXPECT_TRUE(ReachedGoal(w, -1.81, 0.5, 0.0));
  EXPECT_FALSE(ReachedGoal(w, 1.2, 1.7, 0.0));
  // a course without an exit square only has its goal line
  const CourseWorld flat = Build("flat");
  EXPECT_FALSE(ReachedGoal(flat, 0.0, -50.0, 0.0));
  EXPECT_TRUE(ReachedGoal(flat, flat.goal_x, 0.0, 0.0));
}

TEST(RoughCourse, SeededReproducibleAndMaxHeightSettable) {
  const CourseWorld a = Build("rough", {}, 11);
  EXPECT_EQ(a.heightfields[0].data, Build("rough", {}, 11).heightfields[0].data);
  EXPECT_NE(a.heightfields[0].data, Build("rough", {}, 12).heightfields[0].data);
  const Probe p(Build("rough", {"max_height=0.03"}, 11));
  double highest = 0;
  for (double x = -1.5; x < 1.5; x += 0.02) highest = std::max(highest, p.Height(x, 0.7));
  EXPECT_LE(highest, 0.03 + 1e-9);
  EXPECT_GT(highest, 0.0);
}

// the mixed course in a fixed order: each section where CourseWorld::sections says, with its drawn
// dimension in its range, probed along the strip's centre line.
TEST(MixedCourse, SectionsLieWhereListedWithTheirDrawnDimensions) {
  const double level = 0.40;
  const CourseWorld w = Build("mixed", {"order=rough,gap,obstacle,stairs"}, 5);
  ASSERT_EQ(w.sections.size(), 9u);
  const char* kinds[] = {"flat",     "rough", "flat",   "gap", "flat",
                         "obstacle", "flat",  "stairs", "flat"};
  for (size_t i = 0; i < w.sections.size(); ++i) {
    EXPECT_EQ(w.sections[i].kind, kinds[i]) << i;
    if (i > 0) {
      EXPECT_DOUBLE_EQ(w.sections[i].x0, w.sections[i - 1].x1) << i;
    }
  }
  const TerrainSection &rough = w.sections[1], &gap = w.sections[3], &obstacle = w.sections[5],
                       &stairs = w.sections[7];
  EXPECT_DOUBLE_EQ(w.sections[0].x0, 0.0);
  EXPECT_DOUBLE_EQ(w.sections[0].x1, 0.8);  // the approach
  EXPECT_NEAR(rough.x1 - rough.x0, 1.5, 1e-12);
  EXPECT_GE(rough.size, 0.02);
  EXPECT_LE(rough.size, 0.08);
  EXPECT_GE(gap.size, 0.08);
  EXPECT_LE(gap.size, 0.22);
  EXPECT_GE(obstacle.size, 0.04);
  EXPECT_LE(obstacle.size, 0.10);
  EXPECT_GE(stairs.size, 0.04);
  EXPECT_LE(stairs.size, 0.08);
  EXPECT_EQ(SectionAt(w, 0.5 * (gap.x0 + gap.x1)), &gap);
  EXPECT_EQ(SectionAt(w, -0.5), nullptr);

  const Probe p(w);
  EXPECT_NEAR(p.Height(0.4), level, 1e-9);
  double lowest = 1.0, highest = 0.0;  // the rough patch on top of the strip
  for (double x = rough.x0; x < rough.x1; x += 0.01) {
    lowest = std::min(lowest, p.Height(x, 0.3));
    highest = std::max(highest, p.Height(x, 0.3));
  }
  EXPECT_NEAR(lowest, level, 1e-6);
  EXPECT_LE(highest, level + rough.size + 1e-6);
  EXPECT_GT(highest, level);
  // the gap goes down to the floor and is as wide as drawn
  const auto low = LowIntervals(p, gap.x0 - 0.1, gap.x1 + 0.1, 0.2, kDx);
  ASSERT_EQ(low.size(), 1u);
  EXPECT_NEAR(low[0].first, gap.x0, 2 * kDx);
  EXPECT_NEAR(low[0].second - low[0].first, gap.size, 2 * kDx);
  EXPECT_NEAR(p.Height(0.5 * (gap.x0 + gap.x1)), 0.0, 1e-9);
  // the obstacle, then the old level again
  EXPECT_NEAR(p.Height(0.5 * (obstacle.x0 + obstacle.x1)), level + obstacle.size, 1e-9);
  EXPECT_NEAR(p.Height(obstacle.x1 + 0.1), level, 1e-9);
  // three stairs of 0.43 m, then the strip goes on at the top, where the goal is
  EXPECT_NEAR(stairs.x1 - stairs.x0, 3 * 0.43, 1e-9);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(p.Height(stairs.x0 + (k + 0.5) * 0.43), level + (k + 1) * stairs.size, 1e-9) << k;
  }
  const double top = level + 3 * stairs.size;
  EXPECT_DOUBLE_EQ(w.sections.back().level, top);
  EXPECT_NEAR(p.Height(w.goal_x), top, 1e-9);
  EXPECT_DOUBLE_EQ(w.goal_x, stairs.x1 + 0.5);
  EXPECT_TRUE(ReachedGoal(w, w.goal_x, 0.0, top + kWalkingBodyZ));
  EXPECT_FALSE(ReachedGoal(w, w.goal_x, 0.0, level + kWalkingBodyZ));  // beside the strip, low
  // off the strip's side: the floor
  EXPECT_NEAR(p.Height(0.4, 2.1), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.ground_z, level);
}

// seeded: every order equally likely (each kind seen at each place over 48 seeds), the same seed
// the same course, and the dimensions drawn per seed.
TEST(MixedCourse, TheSeedDrawsTheOrderAndTheDimensions) {
  std::set<std::string> seen;  // "place:kind"
  std::set<double> gaps;
  for (std::uint64_t seed = 1; seed <= 48; ++seed) {
    const CourseWorld w = Build("mixed", {}, seed);
    ASSERT_EQ(w.sections.size(), 9u);
    for (int place = 0; place < 4; ++place) {
      seen.insert(std::to_string(place) + ":" + w.sections[2 * place + 1].kind);
      if (w.sections[2 * place + 1].kind == "gap") gaps.insert(w.sections[2 * place + 1].size);
    }
  }
  EXPECT_EQ(seen.size(), 16u);
  EXPECT_EQ(gaps.size(), 48u);
  const CourseWorld a = Build("mixed", {}, 7), b = Build("mixed", {}, 7);
  EXPECT_EQ(a.worldbody_xml, b.worldbody_xml);
  EXPECT_EQ(a.heightfields[0].data, b.heightfields[0].data);
  EXPECT_NE(a.worldbody_xml, Build("mixed", {}, 8).worldbody_xml);
}

TEST(MixedCourse, ABadOrderOrAnEmptyRangeIsAClearError) {
  for (const char* order :
       {"order=rough,gap,gap,stairs", "order=rough,gap", "order=rough,gap,obstacle,stairs,rough",
        "order=hills,gap,obstacle,stairs"}) {
    EXPECT_THAT(testing::ErrorOf([&] { MakeCourse("mixed", {order}); }),
                ::testing::HasSubstr("rough, gap, obstacle and stairs, each once"))
        << order;
  }
  EXPECT_THAT(testing::ErrorOf([&] {
                MakeCourse("mixed", {"gap_lo=0.2", "gap_hi=0.1"});
              }),
              ::testing::HasSubstr("gap_lo 0.2 is above gap_hi 0.1"));
}

TEST(Heightfields, AMissingOrMisSizedFieldIsAClearError) {
  CourseWorld w = Build("rough", {}, 11);
  CourseWorld wrong_size = w;
  wrong_size.heightfields[0].data.pop_back();
  EXPECT_THAT(testing::ErrorOf([&] { CompileTerrain(wrong_size); }),
              ::testing::HasSubstr("heightfield 'rough_field' has 1520 values for 39 x 39"));
  CourseWorld wrong_name = w;
  wrong_name.heightfields[0].name = "nowhere";
  EXPECT_THAT(testing::ErrorOf([&] { CompileTerrain(wrong_name); }),
              ::testing::HasSubstr("heightfield 'nowhere' is not in the model"));
}

}  // namespace
}  // namespace sarnwalk::sim
