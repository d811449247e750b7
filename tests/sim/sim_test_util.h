#pragma once
// Helpers for the sim tests: the robot file, a flat world, and the standing command.
#include <string>

#include <gtest/gtest.h>

#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/simulation.h"

namespace sarnwalk::sim::test_util {

inline std::string RobotXml() {
  return io::ReadFile(std::string(SARNWALK_SOURCE_DIR) + "/models/amos2.xml");
}

// a flat plane at z = 0 (the floor has priority, so its solref and friction decide the contacts).
inline CourseWorld FlatWorld() {
  CourseWorld w;
  w.asset_xml = R"(<texture name="grid" type="2d" builtin="checker" rgb1="0.35 0.4 0.45"
      rgb2="0.25 0.3 0.35" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8"/>)";
  w.worldbody_xml = R"(<light pos="0 0 4" dir="0 0 -1" directional="true" diffuse="0.5 0.5 0.5"/>
    <geom name="floor" type="plane" size="10 10 0.1" material="grid" priority="1"
          friction="1.5 0.005 0.0001" solref="0.02 1"/>)";
  w.goal_x = 5.0;
  w.region_end_x = 5.0;
  return w;
}

}  // namespace sarnwalk::sim::test_util
