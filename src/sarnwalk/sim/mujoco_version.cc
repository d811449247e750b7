#include "sarnwalk/sim/mujoco_version.h"

#include <mujoco/mujoco.h>

#include "sarnwalk/common/error.h"

namespace sarnwalk::sim {
namespace {

std::string Dotted(int version) {
  return std::to_string(version / 1000000) + "." + std::to_string(version / 1000 % 1000) + "." +
         std::to_string(version % 1000);
}

}  // namespace

std::string MujocoVersion() { return Dotted(mj_version()); }

std::string MujocoVersionMismatch(int header, int library) {
  if (header == library) return "";
  return "MuJoCo library " + Dotted(library) + " loaded, but sarnwalk was compiled against the " +
         Dotted(header) + " headers; rebuild (make) after scripts/install-deps.sh, or remove the " +
         "other libmujoco from LD_LIBRARY_PATH";
}

void RequireMatchingMujoco() {
  const std::string mismatch = MujocoVersionMismatch(mjVERSION_HEADER, mj_version());
  if (!mismatch.empty()) throw UserError(mismatch);
}

}  // namespace sarnwalk::sim
