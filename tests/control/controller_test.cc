// The controller registry and the open-loop gait player.
#include "sarnwalk/control/controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sarnwalk/common/error.h"
#include "sarnwalk/control/open_loop_controller.h"
#include "sarnwalk/neural/gaits.h"
#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::control {
namespace {

TEST(ControllerRegistry, MakesOpenLoopByNameAndListsNamesOtherwise) {
  auto c = MakeController("open-loop", {});
  EXPECT_EQ(c->name(), "open-loop");
  EXPECT_THAT([] { MakeController("adaptiv", {}); },
              ::testing::ThrowsMessage<UserError>(::testing::HasSubstr("valid: open-loop")));
  ControllerConfig bad;
  bad.gait = "gallop";
  EXPECT_THAT([&] { MakeController("open-loop", bad); },
              ::testing::ThrowsMessage<UserError>(::testing::HasSubstr("tripod")));
}

TEST(OpenLoopController, PlaysTheNetworkAndIgnoresTheSensors) {
  ControllerConfig cfg;
  cfg.gait = "tripod";
  OpenLoopController c(cfg);
  neural::LocomotionParams lp;
  lp.mi = neural::GaitMi("tripod");
  neural::LocomotionNetwork net(lp);
  SensorFrame quiet, loud;
  loud.foot_contact.fill(1.0);
  loud.front_range.fill(1.0);
  loud.body_rpy = {0.5, 0.5, 0.5};
  for (int k = 0; k < 200; ++k) {
    const MotorCommand expected = net.Step();
    const MotorCommand& got = c.Step(k % 2 ? quiet : loud);
    ASSERT_EQ(got, expected) << "tick " << k;
    for (double m : got) ASSERT_LE(std::abs(m), 1.0);
  }
}

TEST(OpenLoopController, ResetRestartsTheRhythm) {
  OpenLoopController c({});
  std::vector<MotorCommand> first;
  for (int k = 0; k < 50; ++k) first.push_back(c.Step({}));
  c.Reset();
  for (int k = 0; k < 50; ++k) ASSERT_EQ(c.Step({}), first[k]);
}

}  // namespace
}  // namespace sarnwalk::control
