#pragma once
// Ground elasticity: the one mapping from the paper's terrain "elasticity" (Dasgupta et al. 2015,
// section 4.2 and Fig. 9: 1.0 hard, 5.0 moderately elastic, 10.0 highly elastic ground) to MuJoCo
// contact parameters. No code of the original work defines this value (the elasticity e of an
// lpzrobots material scales its contact damping by 1 - e, so it is meant to lie in [0, 1]; above 1
// the damping turns negative), so sarnwalk defines it here, once (docs/deviations.md):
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
// Measured (tests/sim/elasticity_test.cc, 5 kg box dropped 0.10 m onto the layer alone;
// tests/experiment/trial_test.cc, AMOS II walking tetrapod), at e = 1 / 5 / 10:
//   box max penetration 5 / 18 / 29 mm, box rebound 0 / 4 / 12 mm,
//   robot foot sink mean 0.6 / 2.3 / 4.2 mm, max 2.9 / 13 / 22 mm.
//
// Elastic ground is a layer of finite thickness over a rigid base: on ground with e > 1 every
// terrain geom gets an invisible copy `layer` lower (GroundParams, default kElasticLayer = 2 cm)
// with the hard contact (e = 1). Without the base a leg pushed into the e = 10 heightfield of the
// rough course sank 3-8 cm, as deep as the terrain's steps, where MuJoCo's heightfield (a set of
// prisms) pressed it from opposite prism sides (horizontal contact normals of opposite sign,
// 200-370 N each) and threw the robot (seed 1, 17.4-17.6 s: a 0.6 m jump, then a fall). With it
// the elastic-terrain experiment (20 trials) at e = 10 had 2 falls of 20 for the adaptive neuron
// (12 without) and 0 for SARN (4). On flat e = 10 ground the feet sink at most 1.8 cm (tetrapod,
// 60 s), so normal walking there does not reach the base; the 5 kg box stops at 20 mm.
//
// The (timeconst, dampratio) form keeps MuJoCo's safety clamp tc >= 2 timestep, so the hard floor
// never overshoots at coarse time steps (the direct "-k -b" form with b dt > 1 does). Terrain geoms
// carry priority 1, so these parameters (and the ground friction) govern every robot-ground contact
// whatever the robot's own geoms say.
#include <array>
#include <string>

namespace sarnwalk::sim {

inline constexpr double kHardTimeConst = 0.01;   // s, contact time constant at elasticity 1
inline constexpr double kHardDampRatio = 1.0;    // zeta at elasticity 1
inline constexpr double kMaxElasticity = 100.0;  // highest accepted elasticity
inline constexpr double kElasticLayer = 0.02;    // m, default thickness of an elastic layer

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

// whether terrain of this elasticity and layer thickness gets a rigid base (elasticity > 1, layer >
// 0).
bool HasRigidBase(double elasticity, double layer);

// MJCF attributes of the invisible rigid base copy: hard contact, transparent, no material.
std::string RigidBaseAttributes(double friction);

}  // namespace sarnwalk::sim
