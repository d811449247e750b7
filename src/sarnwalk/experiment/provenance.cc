#include "sarnwalk/experiment/provenance.h"

#include "sarnwalk/sim/mujoco_version.h"
#include "sarnwalk/version.h"

namespace sarnwalk::experiment {

nlohmann::json Provenance() {
  return {{"sarnwalk", kVersion}, {"commit", kCommit}, {"mujoco", sim::MujocoVersion()}};
}

}  // namespace sarnwalk::experiment
