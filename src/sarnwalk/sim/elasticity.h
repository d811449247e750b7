#pragma once
// Ground elasticity: the one mapping from the paper's terrain "elasticity" (Dasgupta et al. 2015,
// section 3: 1.0 hard, 5.0 moderately elastic, 10.0 highly elastic ground) to MuJoCo contact
// parameters. No code base of the original work defines this value (reference robot-model.md
// section 5.2), so sarnwalk defines it here, once:
//
//   zeta(e) = 1 / sqrt(e)                damping ratio of the contact spring (1 = critical)
//   k(e)    = k_hard / e                 stiffness per unit effective mass, 1/s^2
//   tc(e)   = 1 / (zeta sqrt(k)) = tc_hard e         contact time constant, s
//   solref  = "tc(e) zeta(e)"            MuJoCo's (timeconst, dampratio) form, so that
//             b = 2 / (dmax tc) and k = d / (dmax^2 tc^2 zeta^2) (MuJoCo's soft-contact model)
//   solimp  = "0.9 0.95 0.001 0.5 2"     fixed (MuJoCo's default impedance)
//
// with tc_hard = 0.01 s (k_hard = 1/tc_hard^2 = 10000 1/s^2, critically damped: a stiff,
// non-bouncing floor). Larger e makes the ground
//   softer:    k down by e, so impact penetration grows ~ sqrt(e) and static sink ~ e;
//   springier: zeta down by sqrt(e), so a dropped body rebounds (zeta = 0.45 at e = 5, 0.32 at 10).
// Measured (tests/sim/elasticity_test.cc, 5 kg box dropped 0.10 m; tests/experiment/trial_test.cc,
// AMOS II walking tetrapod), at e = 1 / 5 / 10:
//   box max penetration 5 / 18 / 29 mm, box rebound 0 / 4 / 12 mm,
//   robot foot sink mean 0.6 / 2.3 / 4.2 mm, max 2.9 / 13 / 22 mm.
// The (timeconst, dampratio) form keeps MuJoCo's safety clamp tc >= 2 timestep, so the hard floor
// never overshoots at coarse time steps (the direct "-k -b" form with b dt > 1 does).
// Terrain geoms carry priority 1, so these parameters (and the ground friction) govern every
// robot-ground contact whatever the robot's own geoms say.
#include <array>
#include <string>

namespace sarnwalk::sim {

inline constexpr double kHardTimeConst = 0.01;   // s, contact time constant at elasticity 1
inline constexpr double kHardDampRatio = 1.0;    // zeta at elasticity 1
inline constexpr double kMaxElasticity = 100.0;  // highest accepted elasticity

struct GroundContact {
  double time_const = kHardTimeConst;  // tc, s
  double damp_ratio = kHardDampRatio;  // zeta, dimensionless
  double stiffness = 0.0;              // k = 1 / (tc zeta)^2, 1/s^2 (before d/dmax^2)
  double damping = 0.0;                // b = 2 / tc, 1/s (before 1/dmax)
  std::array<double, 2> solref{};      // MuJoCo solref (timeconst, dampratio)
  std::array<double, 5> solimp{0.9, 0.95, 0.001, 0.5, 2.0};  // MuJoCo solimp
};

// the contact parameters for elasticity e (asserts e >= 1; user input is range-checked before).
GroundContact ElasticGround(double elasticity);

// MJCF attributes for a terrain geom: ` solref="..." solimp="..." friction="mu 0.005 0.0001"
// priority="1" contype="1" conaffinity="1"` (leading space).
std::string GroundGeomAttributes(double elasticity, double friction);

}  // namespace sarnwalk::sim
