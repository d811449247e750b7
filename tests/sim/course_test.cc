// Course geometry checked by vertical ray probes (mj_ray) onto the compiled world.
#include "sarnwalk/sim/course.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sarnwalk/common/error.h"
#include "sarnwalk/sim/terrain_probe.h"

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
  EXPECT_THAT(names, ::testing::ElementsAre("flat", "gap", "rough", "obstacle", "stairs"));
}

TEST(CourseRegistry, UnknownCourseListsTheValidOnes) {
  try {
    MakeCourse("swamp");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("swamp"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("flat, gap, rough, obstacle, stairs"));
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

TEST(GapCourse, DefaultHasTwoGapsOfTheStatedWidthsBetweenPlatforms10cmHigh) {
  const CourseWorld w = Build("gap");
  Probe p(w);
  EXPECT_NEAR(p.Height(0.0), 0.10, 1e-9);
  const auto gaps = LowIntervals(p, -0.5, 4.0, 0.05, kDx);
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_NEAR(gaps[0].second - gaps[0].first, 0.15, 2 * kDx);
  EXPECT_NEAR(gaps[1].second - gaps[1].first, 0.11, 2 * kDx);
  EXPECT_NEAR(gaps[0].first, 0.5, 2 * kDx);                   // approach
  EXPECT_NEAR(gaps[1].first - gaps[0].second, 0.8, 2 * kDx);  // stretch between the gaps
  // gap floor is the ground plane, platforms 0.10 m above it
  EXPECT_NEAR(p.Height(0.5 * (gaps[0].first + gaps[0].second)), 0.0, 1e-9);
  EXPECT_NEAR(p.Height(gaps[0].second + 0.1), 0.10, 1e-9);
  EXPECT_NEAR(p.Height(gaps[1].second + 0.1), 0.10, 1e-9);
  EXPECT_NEAR(w.region_end_x, gaps[1].second, 2 * kDx);
  EXPECT_GT(w.goal_x, w.region_end_x);
  EXPECT_NEAR(p.Height(w.goal_x + 0.3), 0.10, 1e-9);  // the landing continues past the goal
  EXPECT_DOUBLE_EQ(w.ground_z, 0.10);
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
}

TEST(RoughCourse, HeightsWithinBoundOnLevelsAndSeededReproducible) {
  const double max_h = 0.08;
  const CourseWorld w = Build("rough", {}, 11);
  Probe p(w);
  double highest = 0;
  int cells_high = 0, cells = 0;
  for (double x = 0.5 + 0.075; x < 2.5; x += 0.15) {
    for (double y = -0.8 + 0.075; y < 0.8; y += 0.15) {
      const double h = p.Height(x, y);
      EXPECT_LE(h, max_h + 1e-9);
      EXPECT_GE(h, -1e-9);
      // on one of the 4 levels 0, max/3, 2max/3, max
      const double level = h / (max_h / 3);
      EXPECT_NEAR(level, std::round(level), 1e-6);
      highest = std::max(highest, h);
      cells_high += h > 0.5 * max_h;
      ++cells;
    }
  }
  EXPECT_NEAR(highest, max_h, 1e-9);
  EXPECT_GT(cells_high, cells / 4);       // about half the cells are on the two upper levels
  EXPECT_NEAR(p.Height(0.3), 0.0, 1e-9);  // flat approach
  EXPECT_NEAR(p.Height(2.7), 0.0, 1e-9);  // flat after the patch
  // same seed, same terrain; another seed, another terrain
  EXPECT_EQ(w.worldbody_xml, Build("rough", {}, 11).worldbody_xml);
  const CourseWorld other = Build("rough", {}, 12);
  EXPECT_NE(w.worldbody_xml, other.worldbody_xml);
  Probe q(Build("rough", {}, 11));
  for (double x = 0.55; x < 2.5; x += 0.1) EXPECT_EQ(p.Height(x, 0.1), q.Height(x, 0.1));
}

TEST(RoughCourse, MaxHeightIsSettable) {
  Probe p(Build("rough", {"max_height=0.03", "levels=2"}, 3));
  double highest = 0;
  for (double x = 0.5; x < 2.5; x += 0.05) highest = std::max(highest, p.Height(x, 0.05));
  EXPECT_NEAR(highest, 0.03, 1e-9);
}

}  // namespace
}  // namespace sarnwalk::sim
