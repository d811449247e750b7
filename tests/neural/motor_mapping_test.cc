#include "sarnwalk/neural/motor_mapping.h"

#include <gtest/gtest.h>

namespace sarnwalk::neural {
namespace {

constexpr double kEps = 1e-12;

TEST(MotorMapping, WalkingRangesInDegrees) {
  // TC: premotor range [-0.91, 0.91] onto the walking range, deg / 70 (middle deg / 60)
  EXPECT_NEAR(MapJoint(kTcFrontMap, -0.91, 0), 0.0 / 70, kEps);
  EXPECT_NEAR(MapJoint(kTcFrontMap, 0.91, 0), 50.0 / 70, kEps);
  EXPECT_NEAR(MapJoint(kTcMiddleMap, -0.91, 0), -30.0 / 60, kEps);
  EXPECT_NEAR(MapJoint(kTcMiddleMap, 0.91, 0), 20.0 / 60, kEps);
  EXPECT_NEAR(MapJoint(kTcHindMap, -0.91, 0), -60.0 / 70, kEps);
  EXPECT_NEAR(MapJoint(kTcHindMap, 0.0, 0), -35.0 / 70, kEps);
  // CTr: [-1, 0.96] onto 45 ... 75 deg, deg / 75
  EXPECT_NEAR(MapJoint(kCtrMap, -1.0, 0), 45.0 / 75, kEps);
  EXPECT_NEAR(MapJoint(kCtrMap, 0.96, 0), 1.0, kEps);
  // FTi: [-1, 1] onto -130 ... -120 deg, (deg + 75) / 55
  EXPECT_NEAR(MapJoint(kFtiMap, -1.0, 0), -1.0, kEps);
  EXPECT_NEAR(MapJoint(kFtiMap, 1.0, 0), (-120.0 + 75) / 55, kEps);
}

TEST(MotorMapping, OffsetsShiftTheRangeAndCommandsAreClipped) {
  Premotor pm;
  pm.ctr.fill(-1.0);
  pm.fti.fill(-1.0);
  pm.tc.fill(0.0);
  LegAdaptation adapt;
  adapt.ctr_offset_deg[kR0] = 15.0;  // searching: leg down
  adapt.fti_offset_deg[kR0] = 20.0;  // and tibia extended
  adapt.backbone = 0.3;
  MotorCommand cmd;
  MapToMotors(pm, adapt, cmd);
  EXPECT_NEAR(cmd[kCR0], (45.0 - 15.0) / 75, kEps);
  EXPECT_NEAR(cmd[kFR0], (-130.0 + 20.0 + 75) / 55, kEps);
  EXPECT_NEAR(cmd[kCR1], 45.0 / 75, kEps);  // other legs untouched
  EXPECT_NEAR(cmd[kFR1], -1.0, kEps);
  EXPECT_NEAR(cmd[kBJ], 0.3, kEps);
  // the TC offset raises the forward limit only: 0 ... 50 + off deg for a front leg
  adapt.tc_offset_deg[kL0] = 10.0;
  pm.tc[kL0] = 0.91;
  MapToMotors(pm, adapt, cmd);
  EXPECT_NEAR(cmd[kTL0], 60.0 / 70, kEps);
  pm.tc[kL0] = -0.91;
  MapToMotors(pm, adapt, cmd);
  EXPECT_NEAR(cmd[kTL0], 0.0, kEps);
  // out-of-range inputs and offsets are clipped to [-1, 1]
  pm.fti.fill(-1.5);
  adapt.ctr_offset_deg[kR1] = -200.0;
  adapt.backbone = 4.0;
  MapToMotors(pm, adapt, cmd);
  EXPECT_EQ(cmd[kFR2], -1.0);
  EXPECT_EQ(cmd[kCR1], 1.0);
  EXPECT_EQ(cmd[kBJ], 1.0);
}

TEST(MotorMapping, TheElevatorSetsCtrAndFtiAndFreezesTc) {
  Premotor pm;
  pm.tc.fill(0.5);
  LegAdaptation adapt;
  MotorCommand cmd;
  MapToMotors(pm, adapt, cmd);
  const double tc_before = cmd[kTR1];
  pm.tc.fill(-0.5);  // the CPG moves on
  adapt.elevator[kR1] = true;
  adapt.ctr_offset_deg[kR1] = 10.0;  // ignored while the elevator acts
  MapToMotors(pm, adapt, cmd);
  EXPECT_EQ(cmd[kTR1], tc_before);  // frozen at the previous command
  EXPECT_EQ(cmd[kCR1], 1.0);        // fully up (75 deg)
  EXPECT_EQ(cmd[kFR1], 0.8);
  EXPECT_NEAR(cmd[kTR0], MapJoint(kTcFrontMap, -0.5, 0), kEps);  // other legs follow the CPG
  adapt.elevator_fti_cmd = 3.0;  // clipped like every command
  MapToMotors(pm, adapt, cmd);
  EXPECT_EQ(cmd[kFR1], 1.0);
}

TEST(MotorMapping, DefaultBackboneIsTheNormalPosition) {
  MotorCommand cmd;
  MapToMotors(Premotor{}, LegAdaptation{}, cmd);
  EXPECT_NEAR(cmd[kBJ] * 45.0, -2.25, kEps);  // deg
}

}  // namespace
}  // namespace sarnwalk::neural
