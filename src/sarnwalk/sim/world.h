#pragma once
// What a course contributes to the MuJoCo world around the robot (models/amos2.xml): MJCF text for
// the terrain, where the robot starts and where the goal line is. Courses (course.h) produce it; the
// Simulation (simulation.h) compiles robot + world into one mjModel.
#include <string>

namespace sarnwalk::sim {

struct CourseWorld {
  std::string asset_xml;       // MJCF inside <asset> (hfields, textures, materials); may be empty
  std::string worldbody_xml;   // MJCF inside <worldbody>: static terrain geoms (boxes, hfields, ...)
  double start_x = 0.0;        // m, robot (rear-body centre) start position
  double start_y = 0.0;        // m
  double start_yaw = 0.0;      // rad, 0 = walking toward +x
  double ground_z = 0.0;       // m, height of the ground under the start pose
  double goal_x = 1.0;         // m, success when the rear-body centre passes x >= goal_x
  double region_end_x = 1.0;   // m, end of the difficult region (gap, rough patch, stairs top)
};

}  // namespace sarnwalk::sim
