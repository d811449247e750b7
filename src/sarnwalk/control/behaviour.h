#pragma once
// The autonomous controller's table (autonomous_controller.h): the gait and the backbone mode of
// each situation the terrain-state estimator tells apart (terrain_estimator.h).
#include <initializer_list>
#include <string>
#include <string_view>

#include "sarnwalk/control/reflexes.h"
#include "sarnwalk/control/terrain_estimator.h"

namespace sarnwalk::control {

// the `autonomous` section: the gait and backbone mode of each situation. The gaits are those the
// forward models have readouts for (forward_model.h kGaitSlotNames).
struct AutonomousParams {
  std::string flat_gait = "wave";
  std::string flat_backbone = "climb";
  std::string step_gait = "wave";
  std::string step_backbone = "climb";
  std::string gap_gait = "caterpillar";
  std::string gap_backbone = "gap";
  std::string rough_gait = "tetrapod";
  std::string rough_backbone = "climb";

  template <class V>
  void Visit(V& v) {
    v("flat_gait", flat_gait,
      {.doc = "gait on flat ground", .choices = {"wave", "tetrapod", "caterpillar"}});
    v("flat_backbone", flat_backbone,
      {.doc = "backbone mode on flat ground", .choices = {"none", "gap", "climb"}});
    v("step_gait", step_gait,
      {.doc = "gait at an obstacle or step ahead", .choices = {"wave", "tetrapod", "caterpillar"}});
    v("step_backbone", step_backbone,
      {.doc = "backbone mode at an obstacle or step ahead", .choices = {"none", "gap", "climb"}});
    v("gap_gait", gap_gait,
      {.doc = "gait when the front legs lose ground",
       .choices = {"wave", "tetrapod", "caterpillar"}});
    v("gap_backbone", gap_backbone,
      {.doc = "backbone mode when the front legs lose ground",
       .choices = {"none", "gap", "climb"}});
    v("rough_gait", rough_gait,
      {.doc = "gait on rough ground", .choices = {"wave", "tetrapod", "caterpillar"}});
    v("rough_backbone", rough_backbone,
      {.doc = "backbone mode on rough ground", .choices = {"none", "gap", "climb"}});
  }
};

// the gait and backbone mode of situation `t`.
struct Behaviour {
  std::string_view gait;
  BackboneMode backbone = BackboneMode::kNone;
};
Behaviour BehaviourOf(const AutonomousParams& p, Terrain t);

}  // namespace sarnwalk::control
