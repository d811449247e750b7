// The servo model (servo.h) against lpzrobots' velocity servo: the torque law, the unloaded
// step response (first-order lag, time constant 1 / K_P), and the static holding stiffness (the
// tanh spring tau = P tanh(2 e / range), small-error stiffness 2 P / range).
#include "sarnwalk/sim/servo.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sarnwalk/sim/joints.h"
#include "sarnwalk/sim/model_loader.h"
#include "sarnwalk/sim/simulation.h"
#include "sim/sim_test_util.h"

namespace sarnwalk::sim {
namespace {

TEST(ServoLaw, SpringAndDampingGiveLpzrobotsLimits) {
  // at zero velocity the torque is lpzrobots' cap P tanh(2|e|/range) (damp = 0 joints)
  for (double e : {0.01, 0.1, 0.5, 1.2}) {
    const double v = kServoKp * e;
    EXPECT_NEAR(ServoDamping(kCtr, e) * v, ServoSpringTorque(kCtr, e), 1e-12);
    EXPECT_NEAR(ServoSpringTorque(kCtr, e), LpzrobotsServoTorque(kCtr, e, 1e9), 1e-12);
    EXPECT_LE(std::abs(ServoSpringTorque(kBackbone, 10 * e)), kBackbone.power);
  }
  // small-error stiffness 2P/range and the e -> 0 limit of the damping (K0 / K_P)
  const double k0 = 2.0 * kCtr.power / kCtr.range_rad();
  EXPECT_NEAR(ServoSpringTorque(kCtr, 1e-4) / 1e-4, k0, 1e-3);
  EXPECT_NEAR(ServoDamping(kCtr, 0.0), k0 / kServoKp, 1e-9);
  EXPECT_NEAR(ServoDamping(kCtr, 1e-7), k0 / kServoKp, 1e-6);
  // the FTi damp offset becomes a 0.27 N m holding friction
  EXPECT_NEAR(ServoFrictionloss(kFti), 26.75 * std::tanh(0.01), 1e-12);
  EXPECT_EQ(ServoFrictionloss(kCtr), 0.0);
}

// one hinge with a 0.23 kg link (about a femur + tibia), no gravity, driven by ApplyServo.
class ServoHinge : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* xml =
        R"(<mujoco><compiler autolimits="true"/><option timestep="0.00465" gravity="0 0 0"/>
      <worldbody><body><joint name="j" type="hinge" axis="1 0 0" limited="true" range="-75 75"/>
        <geom type="capsule" fromto="0 0 0 0 0.1 0" size="0.013" mass="0.23"/></body></worldbody>
      <actuator><motor joint="j" ctrlrange="-26.75 26.75"/></actuator></mujoco>)";
    model_.reset(LoadModelXml(xml));
    data_.reset(mj_makeData(model_.get()));
  }
  // steps with target q* (rad) and an external torque (N m) for `seconds`.
  void Run(double target, double external, double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / model_->opt.timestep));
    for (int i = 0; i < steps; ++i) {
      mj_step1(model_.get(), data_.get());
      ApplyServo(model_.get(), data_.get(), 0, 0, 0, kCtr, target);
      data_->qfrc_applied[0] = external;
      mj_step2(model_.get(), data_.get());
    }
  }
  double q() const { return data_->qpos[0]; }

  UniqueMjModel model_;
  UniqueMjData data_;
};

TEST_F(ServoHinge, StepResponseHasTimeConstantOneOverKp) {
  const double target = 0.5;  // rad
  const double dt = model_->opt.timestep;
  double t63 = -1.0;
  for (int i = 0; i < 400 && t63 < 0; ++i) {
    Run(target, 0.0, dt);
    if (q() >= (1.0 - std::exp(-1.0)) * target) t63 = (i + 1) * dt;
  }
  // lpzrobots: 1 / K_P = 0.191 s
  EXPECT_NEAR(t63, 1.0 / kServoKp, 0.01);
  Run(target, 0.0, 2.0);
  EXPECT_NEAR(q(), target, 1e-3);  // settles on the target (no overshoot beyond it)
  EXPECT_LE(q(), target + 1e-6);
}

TEST_F(ServoHinge, LargeStepsFollowTheSameLag) {
  // lpzrobots' v = K_P e holds for any error: a 1.2 rad step also takes 1/K_P to 63 %
  const double target = -1.2, dt = model_->opt.timestep;
  double t63 = -1.0;
  for (int i = 0; i < 400 && t63 < 0; ++i) {
    Run(target, 0.0, dt);
    if (q() <= (1.0 - std::exp(-1.0)) * target) t63 = (i + 1) * dt;
  }
  EXPECT_NEAR(t63, 1.0 / kServoKp, 0.01);
}

TEST_F(ServoHinge, HoldingStiffnessIsTheTanhSpring) {
  for (double fraction : {0.05, 0.2, 0.5}) {
    SetUp();
    const double load = fraction * kCtr.power;  // N m pushing the joint up
    Run(0.0, load, 3.0);
    const double expected = 0.5 * kCtr.range_rad() * std::atanh(fraction);  // rad
    EXPECT_NEAR(q(), expected, 0.01 * expected) << "load " << load << " N m";
    EXPECT_LT(std::abs(data_->qvel[0]), 1e-4) << "at rest, no limit cycle";
  }
  SetUp();
  Run(0.0, 0.05 * kCtr.power, 3.0);
  const double stiffness = 0.05 * kCtr.power / q();                          // N m / rad
  EXPECT_NEAR(stiffness, 2.0 * kCtr.power / kCtr.range_rad(), 0.01 * 20.4);  // ~20.4 N m/rad
}

// the same on the full robot in free fall (no load): CTr step of 0.3 normalized, sampled each
// physics step (control_period = timestep).
TEST(ServoOnRobot, StepResponseOfEveryJointType) {
  SimParams p;
  p.control_period = 0.0372 / 8;
  p.substeps = 1;
  p.settle_time = 0.0;
  CourseWorld air;
  air.ground_z = 50.0;
  for (Motor motor : {kTR1, kCL0, kFR2, kBJ}) {
    Simulation sim(test_util::RobotXml(), air, p);
    MotorCommand c = StandingCommand();
    const double start = c[motor];
    c[motor] = start + (start > 0 ? -0.3 : 0.3);
    const double goal = c[motor];
    double t63 = -1.0;
    for (int i = 0; i < 400 && t63 < 0; ++i) {
      const double m = sim.Step(c).joint_angle[motor];
      if (std::abs(m - start) >= (1.0 - std::exp(-1.0)) * std::abs(goal - start)) t63 = sim.time();
    }
    EXPECT_NEAR(t63, 1.0 / kServoKp, 0.03) << kMotorNames[motor];
    EXPECT_EQ(sim.status(), SimStatus::kOk) << sim.status_reason();
  }
}

}  // namespace
}  // namespace sarnwalk::sim
