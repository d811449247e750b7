// The autonomous controller: with one behaviour for every situation it is the adaptive controller,
// command for command; a situation switches the CPG's MI, the forward models' readout and the
// backbone mode, and switches back after the hold time; each situation has its entry; its table
// takes only the gaits the forward models have readouts for.
#include "sarnwalk/control/autonomous_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sarnwalk/common/error.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/neural/gaits.h"

namespace sarnwalk::control {
namespace {

forward_model::LegModels Models() {
  forward_model::LegModels m;
  for (auto& leg : m) leg = std::make_unique<forward_model::AdaptiveNeuronModel>();
  return m;
}

// tick k of a made-up walk: contacts that follow each leg's rhythm, a face coming into range
// from tick 900 on, the body pitching.
SensorFrame Frame(int k) {
  SensorFrame f;
  f.time = 0.0372 * k;
  for (int i = 0; i < kNumLegs; ++i) {
    f.foot_contact[i] = std::sin(0.1 * k + i) > 0 ? 1.0 : 0.0;
  }
  const double range = k < 900 ? 0.0 : std::min(1.0, (k - 900) / 200.0);
  f.front_range = {range, 0.5 * range};
  f.body_rpy = {0.0, 0.1 * std::sin(0.01 * k), 0.0};
  return f;
}

TEST(AutonomousController, WithOneBehaviourEverywhereItIsTheAdaptiveController) {
  const auto models = Models();
  ControllerConfig config;
  config.forward_models = &models;
  config.gait = "wave";
  config.reflex.backbone = "climb";
  config.autonomous = {.flat_gait = "wave",
                       .flat_backbone = "climb",
                       .step_gait = "wave",
                       .step_backbone = "climb",
                       .gap_gait = "wave",
                       .gap_backbone = "climb",
                       .rough_gait = "wave",
                       .rough_backbone = "climb"};
  AdaptiveController adaptive(config);
  config.gait = "tetrapod";  // not used: the flat behaviour starts
  config.reflex.backbone = "none";
  AutonomousController autonomous(config);
  bool stepped = false;
  for (int k = 0; k < 2000; ++k) {
    const SensorFrame f = Frame(k);
    ASSERT_EQ(adaptive.Step(f), autonomous.Step(f)) << "tick " << k;
    stepped = stepped || autonomous.estimator().state() == Terrain::kStep;
  }
  EXPECT_TRUE(stepped);  // the estimator did change its state: the table kept the behaviour
}

TEST(AutonomousController, ASituationSwitchesGaitReadoutAndBackboneAndTheHoldSwitchesBack) {
  const auto models = Models();
  ControllerConfig config;
  config.forward_models = &models;
  config.settle.reflex_off_ticks = 10;
  config.terrain.confirm = 0.0;
  config.terrain.hold_step = 10 * config.control_period;  // 10 ticks
  config.terrain.climb_pitch = 1.0;                       // only the range sensors
  config.autonomous.flat_gait = "tetrapod";               // step: wave / climb, the default
  AutonomousController c(config);
  auto expect_behaviour = [&](std::string_view gait, BackboneMode mode, const char* when) {
    const int slot = GaitSlot(gait);
    EXPECT_EQ(c.gait_slot(), slot) << when;
    EXPECT_EQ(c.adaptive().network().mi(), neural::GaitMi(gait)) << when;
    EXPECT_EQ(c.adaptive().backbone_mode(), mode) << when;
    EXPECT_EQ(c.adaptive().reflexes().setup().mode, mode) << when;
  };
  expect_behaviour("tetrapod", BackboneMode::kClimb, "at the start");
  SensorFrame quiet, face;
  face.front_range = {0.9, 0.0};
  // the estimator waits for the end of the quiet ticks: a face seen before does not switch
  for (int k = 0; k < 10; ++k) c.Step(face);
  EXPECT_EQ(c.applied(), Terrain::kFlat);
  c.Step(face);
  EXPECT_EQ(c.applied(), Terrain::kStep);
  expect_behaviour("wave", BackboneMode::kClimb, "at the face");
  EXPECT_EQ(c.Status(), "step: wave / climb");
  // R decays below step_on 0.5 after ln(0.9/0.5) tau / dt = 15.8 ticks; held 10 ticks after that
  int ticks = 0;
  while (c.applied() == Terrain::kStep && ticks < 1000) {
    c.Step(quiet);
    ++ticks;
  }
  const int decay = static_cast<int>(
      std::ceil(std::log(0.9 / 0.5) * config.terrain.range_tau / config.control_period));
  EXPECT_EQ(ticks, decay + 10);
  expect_behaviour("tetrapod", BackboneMode::kClimb, "after the hold");
  EXPECT_EQ(c.Status(), "flat: tetrapod / climb");
}

TEST(AutonomousController, EachSituationHasItsOwnEntryOfTheTable) {
  const AutonomousParams p = {.flat_gait = "tetrapod",
                              .flat_backbone = "none",
                              .step_gait = "wave",
                              .step_backbone = "climb",
                              .gap_gait = "caterpillar",
                              .gap_backbone = "gap",
                              .rough_gait = "wave",
                              .rough_backbone = "gap"};
  const struct {
    Terrain t;
    std::string_view gait;
    BackboneMode mode;
  } expected[] = {{Terrain::kFlat, "tetrapod", BackboneMode::kNone},
                  {Terrain::kStep, "wave", BackboneMode::kClimb},
                  {Terrain::kGap, "caterpillar", BackboneMode::kGap},
                  {Terrain::kRough, "wave", BackboneMode::kGap}};
  for (const auto& e : expected) {
    EXPECT_EQ(BehaviourOf(p, e.t).gait, e.gait) << kTerrainNames[static_cast<int>(e.t)];
    EXPECT_EQ(BehaviourOf(p, e.t).backbone, e.mode) << kTerrainNames[static_cast<int>(e.t)];
  }
}

TEST(AutonomousController, ATableGaitWithoutAReadoutIsRefusedByName) {
  ControllerConfig config;
  config.autonomous.gap_gait = "tripod";
  try {
    AutonomousController c(config);
    FAIL() << "no error for the tripod gait";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("tripod"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("caterpillar"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sarnwalk::control
