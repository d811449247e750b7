#include "sarnwalk/sim/elasticity.h"

#include <cassert>
#include <cmath>
#include <cstdio>

namespace sarnwalk::sim {

GroundContact ElasticGround(double elasticity) {
  assert(elasticity >= 1.0);
  GroundContact c;
  c.damp_ratio = kHardDampRatio / std::sqrt(elasticity);
  c.time_const = kHardTimeConst * elasticity;
  c.stiffness = 1.0 / (c.time_const * c.time_const * c.damp_ratio * c.damp_ratio);
  c.damping = 2.0 / c.time_const;
  c.solref = {c.time_const, c.damp_ratio};
  return c;
}

std::string GroundGeomAttributes(double elasticity, double friction) {
  const GroundContact c = ElasticGround(elasticity);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                " solref=\"%.9g %.9g\" solimp=\"%g %g %g %g %g\" friction=\"%.9g 0.005 0.0001\""
                " priority=\"1\" contype=\"1\" conaffinity=\"1\"",
                c.solref[0], c.solref[1], c.solimp[0], c.solimp[1], c.solimp[2], c.solimp[3],
                c.solimp[4], friction);
  return buf;
}

bool HasRigidBase(double elasticity, double layer) { return elasticity > 1.0 && layer > 0.0; }

std::string RigidBaseAttributes(double friction) {
  return " rgba=\"0 0 0 0\"" + GroundGeomAttributes(1.0, friction);
}

}  // namespace sarnwalk::sim
