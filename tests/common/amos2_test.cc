#include "sarnwalk/common/amos2.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/user_error.h"

namespace sarnwalk {
namespace {

using testing::ErrorOf;

TEST(SensorFrame, BadValuesNameTheSensorAndTheRange) {
  SensorFrame f;
  EXPECT_EQ(ErrorOf([&] { CheckSensorFrame(f); }), "");
  f.foot_contact[kL1] = std::nan("");
  EXPECT_EQ(ErrorOf([&] { CheckSensorFrame(f); }), "sensor foot_contact L1 must be in [0, 1], got nan");
  f.foot_contact[kL1] = 1.0;
  f.front_range[1] = 1.5;
  EXPECT_EQ(ErrorOf([&] { CheckSensorFrame(f); }), "sensor front_range FL_us must be in [0, 1], got 1.5");
  f.front_range[1] = 0.0;
  f.trunk_contact[0] = -0.5;
  EXPECT_EQ(ErrorOf([&] { CheckSensorFrame(f); }),
            "sensor trunk_contact rear must be in [0, 1], got -0.5");
  f.trunk_contact[0] = 1.0;
  f.joint_angle[kCR2] = 1.02;  // overshoot at a joint limit is fine
  EXPECT_EQ(ErrorOf([&] { CheckSensorFrame(f); }), "");
  f.joint_angle[kCR2] = INFINITY;
  EXPECT_EQ(ErrorOf([&] { CheckSensorFrame(f); }), "sensor joint_angle CR2 must be finite, got inf");
}

}  // namespace
}  // namespace sarnwalk
