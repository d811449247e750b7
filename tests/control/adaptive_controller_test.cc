// The adaptive controller: its sensor checks and the reflex rule it chooses.
#include "sarnwalk/control/adaptive_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "sarnwalk/common/error.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/neural/gaits.h"

namespace sarnwalk::control {
namespace {

TEST(AdaptiveController, RejectsANanSensorWithAClearMessage) {
  ControllerConfig config;
  config.gait = "tetrapod";
  AdaptiveController controller(config);
  SensorFrame frame;
  controller.Step(frame);
  frame.foot_contact[kR2] = std::nan("");
  try {
    controller.Step(frame);
    FAIL() << "no error for a NaN foot contact";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "sensor foot_contact R2 must be in [0, 1], got nan");
  }
}

TEST(AdaptiveController, TheAutoRuleIsTheForwardModelsOwnAndTheControlConditionHasNoLegReflexes) {
  forward_model::LegModels an;
  for (auto& m : an) m = std::make_unique<forward_model::AdaptiveNeuronModel>();
  ControllerConfig config;
  config.forward_models = &an;
  EXPECT_EQ(AdaptiveController(config).reflex_rule(), ReflexRule::kManoonpong2013);
  config.reflex.rule = "dead-band";
  EXPECT_EQ(AdaptiveController(config).reflex_rule(), ReflexRule::kDeadBand);
  config.reflex.rule = "auto";  // auto gives each kind of model the rule configured for it
  config.reflex.rule_adaptive_neuron = "dasgupta2015";
  EXPECT_EQ(AdaptiveController(config).reflex_rule(), ReflexRule::kDasgupta2015);
  config.reflex.rule_adaptive_neuron = "auto";  // the registry's rule of the kind
  EXPECT_EQ(AdaptiveController(config).reflex_rule(), ReflexRule::kManoonpong2013);
  config.reflex.rule_adaptive_neuron = "manoonpong2013";
  // without forward models the prediction is the contact: only the dead-band rule makes that
  // zero error, whatever the rule asked for
  config.forward_models = nullptr;
  config.reflex.rule = "manoonpong2013";
  EXPECT_EQ(AdaptiveController(config).reflex_rule(), ReflexRule::kDeadBand);
  config.reflex.rule = "pid";
  EXPECT_THROW(AdaptiveController{config}, UserError);
  // the dasgupta2015 rule takes its PID gains from the MI of the gait in use
  config.forward_models = &an;
  config.reflex.rule = "dasgupta2015";
  for (const char* gait : {"wave", "tetrapod", "caterpillar"}) {
    config.gait = gait;
    const AdaptiveController c(config);
    EXPECT_EQ(c.reflex_rule(), ReflexRule::kDasgupta2015);
    EXPECT_EQ(std::get<Dasgupta2015Rule>(c.reflexes().rule()).mi(), neural::GaitMi(gait)) << gait;
  }
}

}  // namespace
}  // namespace sarnwalk::control
