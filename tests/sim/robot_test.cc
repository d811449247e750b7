// The AMOS II model and the Simulation loop: loading, masses and dimensions, standing, joint signs,
// sensors, invariants over a random rollout, determinism and the instability status.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "sarnwalk/common/error.h"
#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/joints.h"
#include "sarnwalk/sim/mujoco_messages.h"
#include "sarnwalk/sim/simulation.h"
#include "sim/sim_test_util.h"

namespace sarnwalk::sim {
namespace {

using test_util::FlatWorld;
using test_util::RobotXml;

constexpr int kTicksPerSecond = 27;  // 1 / 0.0372 s, rounded

// no floor: the robot falls freely, so its joints move without load (positions are compared in the
// rear-body frame, which stays level in free fall).
CourseWorld AirWorld() {
  CourseWorld w;
  w.ground_z = 50.0;
  return w;
}

SimParams NoSettle() {
  SimParams p;
  p.settle_time = 0.0;
  return p;
}

// position of a body in the rear-body frame (m).
std::array<double, 3> BodyInRear(const Simulation& sim, int f) {
  const mjData* d = sim.data();
  const int r = sim.rear_body_id();
  mjtNum delta[3], local[3];
  mju_sub3(delta, d->xpos + 3 * f, d->xpos + 3 * r);
  mju_mulMatTVec(local, d->xmat + 9 * r, delta, 3, 3);
  return {local[0], local[1], local[2]};
}

std::array<double, 3> FootInRear(const Simulation& sim, Leg leg) {
  return BodyInRear(sim, sim.foot_body_id(leg));
}

void ExpectNoWarnings(const Simulation& sim) {
  EXPECT_EQ(sim.warning_count(), 0);
  EXPECT_EQ(sim.status(), SimStatus::kOk) << sim.status_reason();
}

TEST(RobotModel, LoadsWithoutWarnings) {
  const int before = UnattributedWarningCount();
  Simulation sim(RobotXml(), FlatWorld());
  ExpectNoWarnings(sim);
  EXPECT_EQ(UnattributedWarningCount(), before);
  EXPECT_EQ(sim.model()->nu, kNumMotors);
  EXPECT_NEAR(sim.timestep(), 0.0372 / 8, 1e-12);
}

TEST(RobotModel, TotalMassIsPhysicalLpzrobotsMass) {
  Simulation sim(RobotXml(), FlatWorld());
  double mass = 0.0;
  for (int b = 1; b < sim.model()->nbody; ++b) mass += sim.model()->body_mass[b];
  EXPECT_NEAR(mass, 6.70, 0.067);  // 3.0 + 6 * (3 * 0.19205 + 0.04043) = 6.6995 kg
  EXPECT_NEAR(sim.model()->body_mass[sim.rear_body_id()], 2.1628, 1e-6);
  EXPECT_NEAR(sim.model()->body_mass[sim.front_body_id()], 0.8372, 1e-6);
}

TEST(RobotModel, LegDimensionsMatchReference) {
  Simulation sim(RobotXml(), FlatWorld());
  const mjModel* m = sim.model();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Leg l = static_cast<Leg>(leg);
    const int foot = sim.foot_body_id(l);
    const int tibia = m->body_parentid[foot];
    const int femur = m->body_parentid[tibia];
    const int coxa = m->body_parentid[femur];
    EXPECT_NEAR(mju_norm3(m->body_pos + 3 * femur), 0.035, 1e-9) << "coxa (TC -> CTr)";
    EXPECT_NEAR(mju_norm3(m->body_pos + 3 * tibia), 0.060, 1e-9) << "femur (CTr -> FTi)";
    // FTi -> foot tip: foot centre + half cylinder + radius
    int g = -1;
    for (int i = 0; i < m->ngeom; ++i) {
      if (m->geom_bodyid[i] == foot) g = i;
    }
    ASSERT_GE(g, 0);
    EXPECT_NEAR(mju_norm3(m->body_pos + 3 * foot) + m->geom_size[3 * g + 1] + m->geom_size[3 * g],
                0.1215, 1e-9)
        << "tibia + foot";
    // TC axis 0.080 m from the centreline (0.035 half width + 0.045 shoulder), on the top face
    EXPECT_NEAR(std::abs(m->body_pos[3 * coxa + 1]), 0.080, 1e-9);
    EXPECT_NEAR(m->body_pos[3 * coxa + 2], 0.0325, 1e-9);
  }
}

TEST(RobotModel, StandsStillForTenSeconds) {
  Simulation sim(RobotXml(), FlatWorld());
  const double z0 = sim.sensors().body_position[2];
  // settled stance: trunk centre ~0.038 m, i.e. the trunk bottom ~5 mm above the floor
  EXPECT_GT(z0 - 0.0325, 0.003);
  double z_min = z0, z_max = z0;
  for (int t = 0; t < 10 * kTicksPerSecond; ++t) {
    const SensorFrame& f = sim.Step(StandingCommand());
    z_min = std::min(z_min, f.body_position[2]);
    z_max = std::max(z_max, f.body_position[2]);
    ASSERT_LT(std::abs(f.body_rpy[0]), 0.01);
    ASSERT_LT(std::abs(f.body_rpy[1]), 0.01);
  }
  EXPECT_LT(z_max - z_min, 0.002);  // m: height steady within 2 mm over 10 s
  const auto& p = sim.sensors().body_position;
  EXPECT_LT(std::hypot(p[0], p[1]), 0.01);  // no drift
  ExpectNoWarnings(sim);
}

TEST(RobotModel, StartPoseFollowsWorld) {
  CourseWorld w = FlatWorld();
  w.start_x = 1.0;
  w.start_y = -0.5;
  w.start_yaw = 0.5;
  Simulation sim(RobotXml(), w);
  const SensorFrame& f = sim.sensors();
  EXPECT_NEAR(f.body_position[0], 1.0, 0.01);
  EXPECT_NEAR(f.body_position[1], -0.5, 0.01);
  EXPECT_NEAR(f.body_rpy[2], 0.5, 0.01);
  EXPECT_EQ(f.time, 0.0);
  ExpectNoWarnings(sim);
}

// +1 vs -1 on one joint (the others standing), in free fall: the documented direction.
TEST(RobotModel, JointSignsMoveTheFootTheDocumentedWay) {
  auto pose_after = [](Motor motor, double value) {
    Simulation sim(RobotXml(), AirWorld(), NoSettle());
    MotorCommand c = StandingCommand();
    c[motor] = value;
    for (int t = 0; t < 40; ++t) sim.Step(c);
    EXPECT_EQ(sim.status(), SimStatus::kOk) << sim.status_reason();
    return sim;
  };
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Leg l = static_cast<Leg>(leg);
    const double out = IsLeft(l) ? 1.0 : -1.0;  // outward along y
    {
      const Simulation a = pose_after(TcMotor(l), 1.0), b = pose_after(TcMotor(l), -1.0);
      // 2 * 0.099 m (horizontal TC -> foot distance in stance) * sin(70 or 60 deg)
      EXPECT_GT(FootInRear(a, l)[0] - FootInRear(b, l)[0], 0.15)
          << kLegNames[leg] << " TC +1 forward";
    }
    {
      // with the tibia flexed (standing FTi) a femur 75 deg down folds the foot back up, so compare
      // the foot at CTr +1 and 0 (0.066 m expected), and the femur tip (FTi axis) at +1 and -1
      // (2 * 0.06 * sin 75 deg = 0.116 m)
      const Simulation a = pose_after(CtrMotor(l), 1.0), b = pose_after(CtrMotor(l), -1.0);
      const Simulation level = pose_after(CtrMotor(l), 0.0);
      EXPECT_GT(FootInRear(a, l)[2] - FootInRear(level, l)[2], 0.05)
          << kLegNames[leg] << " CTr +1 up";
      const int tibia = a.model()->body_parentid[a.foot_body_id(l)];
      EXPECT_NEAR(BodyInRear(a, tibia)[2] - BodyInRear(b, tibia)[2], 0.116, 0.002)
          << kLegNames[leg] << " CTr +1 femur up";
    }
    {
      const Simulation a = pose_after(FtiMotor(l), 1.0), b = pose_after(FtiMotor(l), -1.0);
      EXPECT_GT(out * (FootInRear(a, l)[1] - FootInRear(b, l)[1]), 0.05)
          << kLegNames[leg] << " FTi +1 extends outward";
    }
  }
  const Simulation up = pose_after(kBJ, 1.0), down = pose_after(kBJ, -1.0);
  const int front = up.front_body_id(), rear = up.rear_body_id();
  // the front box's x axis expressed in the rear frame: + z = pitched up
  auto front_pitch = [&](const Simulation& s) {
    const mjtNum* rf = s.data()->xmat + 9 * front;
    const mjtNum* rr = s.data()->xmat + 9 * rear;
    const mjtNum x_world[3] = {rf[0], rf[3], rf[6]};
    mjtNum x_rear[3];
    mju_mulMatTVec(x_rear, rr, x_world, 3, 3);
    return std::asin(x_rear[2]);
  };
  EXPECT_NEAR(front_pitch(up), 45.0 * mjPI / 180.0, 0.02) << "BJ +1 front up";
  EXPECT_NEAR(front_pitch(down), -45.0 * mjPI / 180.0, 0.02) << "BJ -1 front down";
}

TEST(RobotModel, LeftAndRightAreMirrored) {
  Simulation sim(RobotXml(), AirWorld(), NoSettle());
  MotorCommand c = StandingCommand();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c[TcMotor(static_cast<Leg>(leg))] = 0.5;
    c[CtrMotor(static_cast<Leg>(leg))] = 0.2;
    c[FtiMotor(static_cast<Leg>(leg))] = -0.3;
  }
  for (int t = 0; t < 40; ++t) sim.Step(c);
  for (int i = 0; i < 3; ++i) {
    const auto r = FootInRear(sim, static_cast<Leg>(i));
    const auto l = FootInRear(sim, static_cast<Leg>(i + 3));
    EXPECT_NEAR(r[0], l[0], 1e-3);
    EXPECT_NEAR(r[1], -l[1], 1e-3);
    EXPECT_NEAR(r[2], l[2], 1e-3);
    EXPECT_GT(r[0] - (i == 0 ? 0.235 : i == 1 ? 0.085 : -0.105), 0.0) << "protracted";
  }
}

TEST(RobotModel, AngleSensorReadsBackTheCommand) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MotorCommand c{};
  for (double& v : c) v = u(rng);
  Simulation air(RobotXml(), AirWorld(), NoSettle());
  for (int t = 0; t < 3 * kTicksPerSecond; ++t) air.Step(c);
  for (int i = 0; i < kNumMotors; ++i) {
    EXPECT_NEAR(air.sensors().joint_angle[i], c[i], 0.005) << kMotorNames[i] << " unloaded";
  }
  // standing on the floor the joints carry the weight: a small servo sag
  Simulation ground(RobotXml(), FlatWorld());
  for (int t = 0; t < kTicksPerSecond; ++t) ground.Step(StandingCommand());
  for (int i = 0; i < kNumMotors; ++i) {
    EXPECT_NEAR(ground.sensors().joint_angle[i], StandingCommand()[i], 0.04)
        << kMotorNames[i] << " standing";
  }
}

TEST(RobotModel, FootContactInStanceAndSwing) {
  Simulation sim(RobotXml(), FlatWorld());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_GT(sim.sensors().foot_contact[leg], 0.8) << kLegNames[leg] << " standing";
  }
  MotorCommand c = StandingCommand();
  c[CtrMotor(kR1)] = 1.0;  // lift the right middle leg
  for (int t = 0; t < kTicksPerSecond; ++t) sim.Step(c);
  const SensorFrame& f = sim.sensors();
  EXPECT_EQ(f.foot_contact[kR1], 0.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (leg != kR1) {
      EXPECT_GT(f.foot_contact[leg], 0.5) << kLegNames[leg];
    }
  }
  ExpectNoWarnings(sim);
}

// the feet's contacts found by geom name (<leg>_foot), not by the body ids FootPenetrations uses.
TEST(RobotModel, FootPenetrationsAreThoseOfTheFootContacts) {
  Simulation sim(RobotXml(), FlatWorld());
  MotorCommand c = StandingCommand();
  c[CtrMotor(kR1)] = 1.0;  // lift the right middle leg: five feet on the floor
  for (int t = 0; t < kTicksPerSecond; ++t) sim.Step(c);
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  std::vector<double> expected;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    bool foot = false, lifted = false;
    for (int g : {con.geom1, con.geom2}) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      const std::string n = name != nullptr ? name : "";
      foot = foot || n.ends_with("_foot");
      lifted = lifted || n == "R1_foot";
    }
    EXPECT_FALSE(lifted) << "the lifted foot touches the floor";
    if (foot) expected.push_back(std::max(0.0, -con.dist));
  }
  std::vector<double> got = {123.0};  // cleared by FootPenetrations
  sim.FootPenetrations(got);
  EXPECT_EQ(got, expected);
  EXPECT_GE(got.size(), 5u);  // one contact or more per foot on the floor
  for (double sink : got) {
    EXPECT_GE(sink, 0.0);
    EXPECT_LT(sink, 0.005);  // m: hard ground, a few mm at most
  }
}

// the trunk-contact sensor against MuJoCo's contact list, by geom name (rear, front).
TEST(RobotModel, TrunkContactIsTheBoxesTouchingTheGround) {
  Simulation sim(RobotXml(), FlatWorld());
  const auto by_name = [&sim](const std::string& geom) {
    const mjModel* m = sim.model();
    const mjData* d = sim.data();
    for (int i = 0; i < d->ncon; ++i) {
      for (int g : {d->contact[i].geom1, d->contact[i].geom2}) {
        const char* name = mj_id2name(m, mjOBJ_GEOM, g);
        if (name != nullptr && geom == name) return true;
      }
    }
    return false;
  };
  EXPECT_EQ(sim.sensors().trunk_contact[0], 0.0);  // standing, after the settling
  EXPECT_EQ(sim.sensors().trunk_contact[1], 0.0);
  MotorCommand c = StandingCommand();
  for (int t = 0; t < kTicksPerSecond; ++t) sim.Step(c);
  EXPECT_EQ(sim.sensors().trunk_contact[0], 0.0);
  EXPECT_EQ(sim.sensors().trunk_contact[1], 0.0);
  EXPECT_FALSE(by_name("rear"));
  for (int leg = 0; leg < kNumLegs; ++leg) c[CtrMotor(static_cast<Leg>(leg))] = 1.0;  // all up
  for (int t = 0; t < 2 * kTicksPerSecond; ++t) sim.Step(c);
  EXPECT_TRUE(by_name("rear"));  // the trunk lies on the floor
  EXPECT_EQ(sim.sensors().trunk_contact[0], 1.0);
  // the tick's contacts include its last physics step's
  if (by_name("front")) {
    EXPECT_EQ(sim.sensors().trunk_contact[1], 1.0);
  }
  ExpectNoWarnings(sim);
}

TEST(RobotModel, FrontRangeSensorsSeeABoxAhead) {
  Simulation open(RobotXml(), FlatWorld());
  EXPECT_EQ(open.sensors().front_range[0], 0.0);
  EXPECT_EQ(open.sensors().front_range[1], 0.0);
  for (double v : open.sensors().leg_ir) EXPECT_EQ(v, 0.0);

  // sensors at x ~ 0.275 m (rear-body frame) and 0.037 m above ground; a wall at x = 0.45 m
  CourseWorld w = FlatWorld();
  w.worldbody_xml += R"(<geom name="wall" type="box" pos="0.55 0 0.1" size="0.1 0.5 0.1"/>)";
  Simulation walled(RobotXml(), w);
  for (int i = 0; i < 2; ++i) {
    const double value = walled.sensors().front_range[i];
    // distance ~ (0.45 - 0.275) / cos(14 deg) = 0.18 m -> (0.40 - 0.18) / 0.40 ~ 0.55
    EXPECT_GT(value, 0.4);
    EXPECT_LT(value, 0.7);
  }
  EXPECT_NEAR(walled.sensors().front_range[0], walled.sensors().front_range[1], 1e-6);
  ExpectNoWarnings(walled);
}

// a stepping pattern that moves every leg: TC swings, CTr lifts, each leg in its own phase.
MotorCommand Paddle(int tick) {
  MotorCommand c = StandingCommand();
  const double phase = 2.0 * mjPI * tick / 30.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c[TcMotor(static_cast<Leg>(leg))] = 0.3 * std::sin(phase + leg);
    c[CtrMotor(static_cast<Leg>(leg))] = 0.6 + 0.3 * std::max(0.0, std::cos(phase + leg));
  }
  return c;
}

void ExpectSameState(const Simulation& a, const Simulation& b) {
  const mjModel* m = a.model();
  for (int i = 0; i < m->nq; ++i) ASSERT_EQ(a.data()->qpos[i], b.data()->qpos[i]) << i;
  for (int i = 0; i < m->nv; ++i) ASSERT_EQ(a.data()->qvel[i], b.data()->qvel[i]) << i;
}

bool MidphaseOn(const Simulation& sim) {
  return (sim.model()->opt.disableflags & mjDSBL_MIDPHASE) == 0;
}

// the midphase is left off where the world is planes and heightfields only (MidphasePaysOff)
TEST(RobotModel, MidphaseOnlyAgainstOtherGeoms) {
  for (const char* name : {"flat", "rough"}) {
    EXPECT_FALSE(MidphaseOn(Simulation(RobotXml(), MakeCourse(name)->Build(1)))) << name;
  }
  for (const char* name : {"obstacle", "stairs", "gap", "mixed"}) {
    EXPECT_TRUE(MidphaseOn(Simulation(RobotXml(), MakeCourse(name)->Build(1)))) << name;
  }
  CourseWorld w = FlatWorld();
  w.worldbody_xml += "<geom type=\"sphere\" pos=\"3 0 0\" size=\"0.1\"/>";
  EXPECT_TRUE(MidphaseOn(Simulation(RobotXml(), w)));
}

// with the midphase on or off, every frame and the state are the same bit for bit, on the rough
// course (the feet on its heightfield) and on a box slab under the whole robot.
TEST(RobotModel, MidphaseChangesNothing) {
  CourseWorld rough = MakeCourse("rough")->Build(1);
  CourseWorld boxed = FlatWorld();  // the robot stands on a 0.01 m slab
  boxed.worldbody_xml += "<geom type=\"box\" pos=\"0 0 0.005\" size=\"0.6 0.6 0.005\"/>";
  boxed.ground_z = 0.01;
  for (const CourseWorld* w : {&rough, &boxed}) {
    Simulation chosen(RobotXml(), *w);
    Simulation other(RobotXml(), *w);
    other.SetMidphase(!MidphaseOn(chosen));
    ASSERT_NE(MidphaseOn(chosen), MidphaseOn(other));
    other.Reset();
    const mjModel* m = chosen.model();
    int world_contacts = 0;  // contacts with a geom other than the floor plane
    for (int t = 0; t < 3 * kTicksPerSecond; ++t) {
      const SensorFrame a = chosen.Step(Paddle(t));
      const SensorFrame b = other.Step(Paddle(t));
      ASSERT_EQ(std::memcmp(&a, &b, sizeof(SensorFrame)), 0) << "tick " << t;
      for (int i = 0; i < chosen.data()->ncon; ++i) {
        const mjContact& c = chosen.data()->contact[i];
        for (int g : c.geom) {
          if (g >= 0 && m->geom_bodyid[g] == 0 && m->geom_type[g] != mjGEOM_PLANE) ++world_contacts;
        }
      }
    }
    EXPECT_GT(world_contacts, 3 * kTicksPerSecond) << "the feet should stand on the terrain";
    ExpectSameState(chosen, other);
    ExpectNoWarnings(chosen);
    ExpectNoWarnings(other);
  }
}

// the leg IR rangefinders left out (SensorOptions): they read 0, and every other value, the
// state included, is the same bit for bit as with them, also where they see something.
TEST(RobotModel, LegIrRaysLeftOutChangeNothingElse) {
  // a wall 0.03 m ahead of the right front leg's IR sensor (range 0.05 m): it reads ~0.4
  Simulation probe(RobotXml(), FlatWorld());
  const int site = mj_name2id(probe.model(), mjOBJ_SITE, "R0_ir");
  ASSERT_GE(site, 0);
  const double face = probe.data()->site_xpos[3 * site] + 0.03;
  CourseWorld w = FlatWorld();
  w.worldbody_xml += "<geom name=\"wall\" type=\"box\" pos=\"" + std::to_string(face + 0.1) +
                     " 0 0.1\" size=\"0.1 0.5 0.1\"/>";
  Simulation cast(RobotXml(), w);
  Simulation bare(RobotXml(), w, {}, {.leg_ir = false});
  EXPECT_TRUE(cast.sensor_options().leg_ir);
  EXPECT_FALSE(bare.sensor_options().leg_ir);
  EXPECT_GT(cast.sensors().leg_ir[kR0], 0.2);
  double seen = 0.0;
  for (int t = 0; t <= 2 * kTicksPerSecond; ++t) {
    SensorFrame a = t == 0 ? cast.sensors() : cast.Step(Paddle(t));
    const SensorFrame b = t == 0 ? bare.sensors() : bare.Step(Paddle(t));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      ASSERT_EQ(b.leg_ir[leg], 0.0) << "tick " << t;
      seen = std::max(seen, a.leg_ir[leg]);
    }
    a.leg_ir = {};
    ASSERT_EQ(std::memcmp(&a, &b, sizeof(SensorFrame)), 0) << "tick " << t;
  }
  EXPECT_GT(seen, 0.2);
  ExpectSameState(cast, bare);
  ExpectNoWarnings(cast);
  ExpectNoWarnings(bare);
}

TEST(RobotModel, RandomRolloutKeepsJointsInRange) {
  Simulation sim(RobotXml(), FlatWorld());
  const mjModel* m = sim.model();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MotorCommand c = StandingCommand();
  constexpr double kLimitSlack = 0.03;  // rad: MuJoCo's joint limits are soft constraints
  for (int t = 0; t < 10 * kTicksPerSecond; ++t) {
    if (t % 5 == 0) {
      for (double& v : c) v = u(rng);  // a new random target every 0.19 s
    }
    const SensorFrame& f = sim.Step(c);
    ASSERT_EQ(sim.status(), SimStatus::kOk) << sim.status_reason();
    ASSERT_EQ(sim.warning_count(), 0);
    for (int i = 0; i < kNumMotors; ++i) {
      const int j = sim.joint_id(static_cast<Motor>(i));
      const double q = sim.data()->qpos[m->jnt_qposadr[j]];
      ASSERT_GE(q, m->jnt_range[2 * j] - kLimitSlack) << kMotorNames[i] << " t=" << f.time;
      ASSERT_LE(q, m->jnt_range[2 * j + 1] + kLimitSlack) << kMotorNames[i] << " t=" << f.time;
      ASSERT_GE(f.joint_angle[i], -1.0 - 0.03);
      ASSERT_LE(f.joint_angle[i], 1.0 + 0.03);
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      ASSERT_GE(f.foot_contact[leg], 0.0);
      ASSERT_LE(f.foot_contact[leg], 1.0);
      ASSERT_GE(f.leg_ir[leg], 0.0);
      ASSERT_LE(f.leg_ir[leg], 1.0);
    }
    for (double v : f.front_range) {
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, 1.0);
    }
  }
}

TEST(RobotModel, RunsAreBitIdentical) {
  auto run = [] {
    Simulation sim(RobotXml(), FlatWorld());
    std::vector<SensorFrame> frames;
    for (int t = 0; t < 2 * kTicksPerSecond; ++t) {
      MotorCommand c = StandingCommand();
      const double phase = 2.0 * mjPI * t / 30.0;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        c[TcMotor(static_cast<Leg>(leg))] = 0.3 * std::sin(phase + leg);
        c[CtrMotor(static_cast<Leg>(leg))] = 0.6 + 0.3 * std::max(0.0, std::cos(phase + leg));
      }
      frames.push_back(sim.Step(c));
    }
    return frames;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(SensorFrame)), 0) << "tick " << i;
  }
}

TEST(RobotModel, ResetRestoresTheStartState) {
  Simulation sim(RobotXml(), FlatWorld());
  const SensorFrame first = sim.sensors();
  MotorCommand c = StandingCommand();
  c[kTR0] = 1.0;
  for (int t = 0; t < 20; ++t) sim.Step(c);
  const SensorFrame again = sim.Reset();
  EXPECT_EQ(std::memcmp(&first, &again, sizeof(SensorFrame)), 0);
}

TEST(RobotModel, NonFiniteCommandMarksUnstable) {
  Simulation sim(RobotXml(), FlatWorld());
  const SensorFrame before = sim.sensors();
  MotorCommand c = StandingCommand();
  c[kCL1] = std::nan("");
  const SensorFrame& after = sim.Step(c);
  EXPECT_EQ(sim.status(), SimStatus::kUnstable);
  EXPECT_NE(sim.status_reason().find("CL1"), std::string::npos);
  EXPECT_EQ(std::memcmp(&before, &after, sizeof(SensorFrame)), 0);
  sim.Step(StandingCommand());  // a no-op now
  EXPECT_EQ(sim.time(), before.time);
  sim.Reset();
  EXPECT_EQ(sim.status(), SimStatus::kOk);
}

TEST(RobotModel, MujocoWarningMarksUnstable) {
  // a world that overflows nothing but whose gravity is absurd: the servos cannot hold and the
  // state blows up; either way the status must say so and no NaN may escape.
  CourseWorld w = FlatWorld();
  w.worldbody_xml +=
      R"(<body name="spinner" pos="3 3 1"><freejoint/><geom type="sphere" size="0.05"/></body>)";
  Simulation sim(RobotXml(), w);
  mjData* d = const_cast<mjData*>(sim.data());  // test only: inject a corrupt state
  const int spinner = mj_name2id(sim.model(), mjOBJ_BODY, "spinner");
  d->qvel[sim.model()->jnt_dofadr[sim.model()->body_jntadr[spinner]]] = 1e300;
  sim.Step(StandingCommand());
  EXPECT_EQ(sim.status(), SimStatus::kUnstable);
  EXPECT_FALSE(sim.status_reason().empty());
  for (double v : sim.sensors().body_position) EXPECT_TRUE(std::isfinite(v));
}

TEST(RobotModel, BadXmlIsAUserError) {
  EXPECT_THROW(
      Simulation("<mujoco><worldbody><geom type='sphere'/></worldbody></mujoco>", FlatWorld()),
      UserError);  // no markers
  CourseWorld w = FlatWorld();
  w.worldbody_xml = "<geom type='nonsense'/>";
  EXPECT_THROW(Simulation(RobotXml(), w), UserError);
  SimParams p;
  p.substeps = 0;
  EXPECT_THROW(Simulation(RobotXml(), FlatWorld(), p), UserError);
}

}  // namespace
}  // namespace sarnwalk::sim
