#pragma once
// The AMOS II servo. It reproduces the servo of lpzrobots, the simulator of the original work: its
// OneAxisServoVel, a velocity servo with a tanh torque cap, evaluated every physics step (with
// lpzrobots' gains, docs/parameters.md):
//
//   e   = q* - q                                  rad, position error
//   v   = K_P e  (|v| dt <= |e|)                   rad/s, commanded velocity, K_P = 5.24 1/s
//   F   = P tanh(2 |e| / (max - min) + damp)       N m, torque cap
//   tau = clip(K_big (v - qdot), -F, F)            N m, K_big -> infinity in ODE (a constraint)
//
// Unloaded it is a first-order lag qdot = K_P e (time constant 1/K_P = 0.19 s); under a static load
// the cap binds and the joint holds where F(e) = tau_load: a tanh spring, small-error stiffness
// K0 = 2P/range (20-28 N m/rad for the legs, 102 for BJ).
//
// This model uses the equivalent form (documented choice; tests/sim/servo_test.cc shows the step
// response and the holding stiffness match):
//
//   tau = D(e) (v - qdot_next),   D(e) = P tanh(2 |e| / range) / (K_P |e|)   (-> K0 / K_P at e = 0)
//       = P tanh(2 e / range)  -  D(e) qdot_next
//
// i.e. the actuator gives the spring term P tanh(2e/range) (within +-P) and the joint gets viscous
// damping D(e), set each physics step in mjModel::dof_damping, which MuJoCo's Euler integrator
// treats implicitly (stable for any D with these light links; an explicit velocity loop with the
// gain needed would need D dt / I < 2, i.e. D < 0.4 N m s/rad for a tibia). Consequences:
//   - unloaded: qdot = K_P e exactly, for any error size (lpzrobots' lag);
//   - static load: tau_load = P tanh(2e/range) exactly (lpzrobots' holding curve);
//   - in between, the torque falls linearly from F at qdot = 0 to 0 at qdot = v, where the
//     lpzrobots gives the full F for any velocity error (ODE's constraint); and a joint driven
//     backward by an impact meets D qdot, which can exceed P for short moments.
//   - damp (FTi: 0.01, a 0.27 N m cap at e = 0) becomes a joint frictionloss P tanh(damp): a capped
//     constraint holding qdot = 0, like lpzrobots' motor at e = 0.
// lpzrobots' |v| dt <= |e| limit never binds here (K_P dt = 0.024).
#include <mujoco/mujoco.h>

#include <cmath>

#include "sarnwalk/sim/joints.h"

namespace sarnwalk::sim {

inline constexpr double kServoKp = 5.24;  // 1/s, maxVel / 2 = 1.7 * 1.961 * pi / 2

// the spring torque P tanh(2e/range) (N m) for position error e (rad).
inline double ServoSpringTorque(const JointSpec& spec, double e) {
  return spec.power * std::tanh(2.0 * e / spec.range_rad());
}

// the velocity-loop damping D(e) (N m s/rad) for position error e (rad).
inline double ServoDamping(const JointSpec& spec, double e) {
  const double x = 2.0 * std::abs(e) / spec.range_rad();
  if (x < 1e-6) return spec.power * 2.0 / spec.range_rad() / kServoKp;  // limit e -> 0
  return spec.power * std::tanh(x) / (kServoKp * std::abs(e));
}

// the constant holding friction P tanh(damp) (N m) that stands in for the damp offset.
inline double ServoFrictionloss(const JointSpec& spec) { return spec.power * std::tanh(spec.damp); }

// lpzrobots' torque law (ODE's velocity constraint with cap), for comparison in tests: the
// torque an exact constraint would apply to hold qdot at v, given the torque `needed` for that.
inline double LpzrobotsServoTorque(const JointSpec& spec, double e, double needed) {
  const double cap = spec.power * std::tanh(2.0 * std::abs(e) / spec.range_rad() + spec.damp);
  return std::fmax(-cap, std::fmin(cap, needed));
}

// one servo for one physics step on a hinge of a compiled model: the actuator's ctrl gets the
// spring torque and the dof's damping D(e). The model is modified (dof_damping), so each
// simulation owns its model.
inline void ApplyServo(mjModel* m, mjData* d, int qpos_adr, int dof_adr, int actuator,
                       const JointSpec& spec, double target) {
  const double e = target - d->qpos[qpos_adr];
  d->ctrl[actuator] = ServoSpringTorque(spec, e);
  m->dof_damping[dof_adr] = ServoDamping(spec, e);
}

}  // namespace sarnwalk::sim
