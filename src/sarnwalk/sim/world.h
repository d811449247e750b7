#pragma once
// What a course contributes to the MuJoCo world around the robot (models/amos2.xml): MJCF text for
// the terrain, where the robot starts and where the goal line is. Courses (course.h) produce it;
// the Simulation (simulation.h) compiles robot + world into one mjModel.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace sarnwalk::sim {

// vertex heights of one <hfield> asset of the course: written into the compiled model by
// WriteHeightfields (model_loader.h), as they are (the XML attribute `elevation` would rescale
// them by their own minimum and maximum).
struct HeightfieldData {
  std::string name;         // the <hfield> asset's name
  int nrow = 0, ncol = 0;   // rows along y (row 0 at -y), columns along x
  std::vector<float> data;  // nrow * ncol values in [0, 1], row-major
};

// m, about the height of the rear-body centre above the ground while the robot walks on flat
// ground (0.043 m standing, 0.041-0.045 m walking: `sarnwalk run flat --controller adaptive
// --gait tetrapod --duration 60 --out DIR`, series.csv z), rounded up
inline constexpr double kWalkingBodyZ = 0.05;

// one stretch of a course along x with one kind of terrain: what is truly under the robot, against
// which a terrain estimator's decisions are scored (the mixed course lists its stretches; the
// single-kind courses list none).
struct TerrainSection {
  std::string kind;  // flat, rough, gap, obstacle, stairs
  double x0, x1;     // m, where it begins and ends
  double size;       // m, drawn: max_height, gap width, obstacle height, riser (flat: 0)
  double level;      // m, the height of the ground it starts from
};

struct CourseWorld {
  std::string asset_xml;      // MJCF inside <asset> (hfields, textures, materials); may be empty
  std::string worldbody_xml;  // MJCF inside <worldbody>: static terrain geoms (boxes, hfields, ...)
  double start_x = 0.0;       // m, robot (rear-body centre) start position
  double start_y = 0.0;       // m
  double start_yaw = 0.0;     // rad, 0 = walking toward +x
  double ground_z = 0.0;      // m, height of the ground under the start pose
  double drop_allowance = 0.0;  // m, how far below ground_z the course's walkable ground goes
                                // (a rough start plateau above the floor); added to the fall check
  double goal_x = 1.0;          // m, success when the rear-body centre passes x >= goal_x
  double region_end_x = 1.0;    // m, end of the difficult region (gap, rough patch, stairs top)
  // m, if > 0: success also when the rear-body centre leaves the square |x - start_x|,
  // |y - start_y| < exit_half_size, on any side (rough: a patch centred on the start)
  double exit_half_size = 0.0;
  // m: the rear-body centre must also be at least this high at the goal (obstacle, stairs: on
  // top, not beside the step after walking round its end); -inf = no height condition
  double goal_min_z = -std::numeric_limits<double>::infinity();
  std::vector<HeightfieldData> heightfields;  // data of the <hfield> assets in asset_xml
  std::vector<TerrainSection> sections;       // in order along x; empty for a single-kind course
};

// the section of `w` at x, or nullptr (before the first, after the last, or none listed).
inline const TerrainSection* SectionAt(const CourseWorld& w, double x) {
  for (const auto& s : w.sections) {
    if (x >= s.x0 && x < s.x1) return &s;
  }
  return nullptr;
}

// the kinds of stretch, in the order of the series column `terrain_truth` (experiment/trial.cc)
// and of importance: a stretch of a later kind ahead matters more to a controller than one of an
// earlier kind.
inline constexpr std::array<std::string_view, 5> kStretchKinds = {"flat", "rough", "stairs",
                                                                  "obstacle", "gap"};

// the truth a terrain estimator is scored against: of the stretches overlapping [x, x + ahead],
// the index in kStretchKinds of the most important kind; -1 if no listed stretch overlaps.
inline int TerrainTruth(const CourseWorld& w, double x, double ahead) {
  int truth = -1;
  for (const auto& s : w.sections) {
    if (s.x1 <= x || s.x0 >= x + ahead) continue;
    const auto kind = std::find(kStretchKinds.begin(), kStretchKinds.end(), s.kind);
    truth = std::max(truth, static_cast<int>(kind - kStretchKinds.begin()));
  }
  return truth;
}

// whether the rear-body centre at (x, y, z) has reached the course's goal: the goal line, or out
// of the exit square, at least goal_min_z high.
inline bool ReachedGoal(const CourseWorld& w, double x, double y, double z) {
  if (z < w.goal_min_z) return false;
  if (x >= w.goal_x) return true;
  return w.exit_half_size > 0.0 &&
         std::max(std::abs(x - w.start_x), std::abs(y - w.start_y)) >= w.exit_half_size;
}

}  // namespace sarnwalk::sim
