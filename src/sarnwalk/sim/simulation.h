#pragma once
// The stepping loop around MuJoCo: one Step() per control tick takes a MotorCommand, runs the servo
// model and the physics substeps, and returns the SensorFrame (common/amos2.h). MuJoCo objects live
// in unique_ptrs with mj_delete* deleters (freed on every path, no manual mj_delete*); MuJoCo's
// warnings are captured in code and counted (never a MUJOCO_LOG.TXT in the working directory); NaN
// or instability ends the trial with a status and a reason (a result, never an exception).
//
// One tick (control_period T, substeps n, physics step dt = T / n):
//   for each of the n substeps: mj_step1 (positions, velocities, contacts, sensors), read the raw
//   sensors, servo torques (servo.h) toward the command's joint targets (joints.h), mj_step2.
// Sensor mapping (documented choices):
//   joint_angle    from qpos at the end of the tick, normalized like the command (joints.h).
//   foot_contact   touch force F of the foot site (N), mapped to min(1, F / (contact_full_load m g))
//                  with m g = 65.7 N the robot's weight; the maximum over the tick's substeps
//                  (lpzrobots latches the extreme per control step). With the default 1/6, a foot
//                  reads ~1 when standing on six legs and clips to 1 in tripod stance.
//   front_range,   rangefinder distance d (m) -> (range - d) / range in [0, 1]; "no hit" (-1) and
//   leg_ir         d >= range -> 0. The maximum over the tick (= the nearest distance), like
//                  lpzrobots' ray sensors. Ranges: 0.40 m (front), 0.05 m (leg IR; 0.013 m in
//                  the original LPZRobots model).
//   body_rpy       roll (+ = left side up), pitch (+ = nose up), yaw (+ = turning left) of the rear
//                  body, from its quaternion (Z-Y-X Euler angles), at the end of the tick.
//   body_position  rear-body centre (m, world) at the end of the tick.
//   trunk_contact  1 if the rear / front box of the trunk touched the world in any of the tick's
//                  substeps (a belly on an edge), else 0. AMOS II has no such sensor; the belly
//                  lift (control/belly_lift.h) reads it.
// Instability: NaN/inf in qpos/qvel/qacc, |qvel| > max_velocity, a MuJoCo warning (bad qacc, buffer
// overflow, ...) or a MuJoCo error -> status kUnstable with a reason; Step() is then a no-op that
// returns the last frame. Runs are deterministic: the same inputs give bit-identical frames.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/sim/mujoco_messages.h"
#include "sarnwalk/sim/world.h"

namespace sarnwalk::sim {

struct SimParams {
  double control_period = 0.0372;  // s per control tick (the controller's update period)
  int substeps = 8;                // physics steps per control tick (timestep = period / substeps)
  double contact_full_load = 1.0 / 6.0;  // fraction of the robot's weight that reads foot_contact 1
  // s of standing before the trial starts (Reset); not a key of its own: a trial sets it from
  // `settle.stand_time` (control/controller.h SettleParams)
  double settle_time = 0.5;
  double max_velocity = 200.0;     // m/s or rad/s: any |qvel| above it is a blow-up

  template <class V>
  void Visit(V& v) {
    v("control_period", control_period, {.unit = "s", .lo = 0.001, .hi = 1.0,
                                         .doc = "time per control tick"});
    v("substeps", substeps, {.unit = "", .lo = 1, .hi = 200, .doc = "physics steps per control tick"});
    v("contact_full_load", contact_full_load,
      {.unit = "", .lo = 0.0, .hi = 1.0, .lo_open = true, .doc = "share of the robot weight read as contact 1"});
    v("max_velocity", max_velocity, {.unit = "m/s|rad/s", .lo = 1.0, .hi = 1e6,
                                     .doc = "joint or body speed treated as a blow-up"});
  }
};

// which optional sensors a simulation computes. The six leg IR rangefinders feed no controller,
// only the series' `ir_*` columns, the Python stepper's frames and the drawn rays; on rough ground
// their rays are about a tenth of a physics step (MuJoCo's heightfield ray tests every cell under
// the ray's path across the field). With leg_ir false MuJoCo does not cast them: their sensor type
// becomes mjSENS_USER, whose value MuJoCo zeroes and leaves to mjcb_sensor, which sarnwalk never
// sets; SensorFrame::leg_ir then reads 0 on every tick. Sensors do not act on the physics, so
// every other value is the same, bit for bit.
struct SensorOptions {
  bool leg_ir = true;
};

// whether MuJoCo's collision midphase pays off for the compiled world (mjDSBL_MIDPHASE). For a
// body pair with more than one geom (the world body holds the whole course), MuJoCo either walks
// the two bodies' trees of oriented bounding boxes to find the geom pairs worth testing (the
// midphase), or tests every geom pair of the two after a bounding-sphere check. Both give the same
// contacts in the same order (MuJoCo sorts the tree's contacts into the pairs' order), so it is a
// choice of speed only. The trees pay off against boxes, whose narrow phase with a capsule is dear;
// against planes and heightfields they do not (the heightfield collider begins with cheap bound
// tests of its own). So: false when every geom of the world body is a plane or a heightfield (the
// flat and the rough course), true otherwise. Simulation sets the flag by it.
bool MidphasePaysOff(const mjModel* m);

enum class SimStatus : int { kOk, kUnstable, kCount };  // kUnstable: NaN, MuJoCo error or blow-up

// `owner` false: the object belongs to someone else (Simulation::ReleaseModel, UseData)
struct MjModelDeleter {
  bool owner = true;
  void operator()(mjModel* m) const {
    if (owner) mj_deleteModel(m);
  }
};
struct MjDataDeleter {
  bool owner = true;
  void operator()(mjData* d) const {
    if (owner) mj_deleteData(d);
  }
};
using UniqueMjModel = std::unique_ptr<mjModel, MjModelDeleter>;
using UniqueMjData = std::unique_ptr<mjData, MjDataDeleter>;

inline constexpr double kFrontRange = 0.40;  // m, front "ultrasonic" sensor range
inline constexpr double kLegIrRange = 0.05;  // m, leg IR sensor range (LPZRobots: 0.0129)

// the shortest positive contact or joint-limit time constant solref[0] of a compiled model, s.
double ShortestTimeConstant(const mjModel* m);

// throws UserError if the physics step control_period / substeps is longer than
// ShortestTimeConstant(m): MuJoCo's safety clamp (time constant >= 2 steps) would then make that
// contact more than twice as soft as the course says, and long steps end in blow-ups that read as
// falls (control_period 1 s, substeps 1: the feet 9.8 m deep). With the hard ground's 0.01 s and
// the default 0.0372 s tick this means substeps >= 4.
void RequireResolvableStep(const mjModel* m, const SimParams& params);

class Simulation {
 public:
  // compiles models/amos2.xml (read by the caller and passed as text) with the course world;
  // throws UserError with MuJoCo's message if the XML does not compile (or the compiler warns),
  // if params are out of range, or if the physics step is too long (RequireResolvableStep).
  // Calls Reset().
  Simulation(const std::string& robot_xml, const CourseWorld& world, const SimParams& params = {},
             const SensorOptions& sensors = {});

  // puts the robot at the start pose in a standing posture (StandingCommand(), joints.h), lets it
  // settle for settle_time on the ground, then sets time to 0; returns the first sensor frame.
  const SensorFrame& Reset();
  // one control tick: servos toward `command` (each value clipped to [-1, 1]) for `substeps`
  // physics steps; returns the sensors at the end of the tick (contacts and ranges as the
  // extreme over the tick).
  const SensorFrame& Step(const MotorCommand& command);

  SimStatus status() const { return status_; }
  const std::string& status_reason() const { return status_reason_; }
  int warning_count() const { return sink_.warnings; }
  double time() const;
  const SensorFrame& sensors() const { return frame_; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  // sharing the MuJoCo objects with another owner (MuJoCo's Python package, whose MjModel takes
  // ownership of a raw mjModel*): ReleaseModel hands the compiled model over (the simulation goes
  // on using it; the new owner deletes it after the simulation is gone); UseData copies the state
  // into `data` (made for model(), e.g. a Python MjData of the released model), goes on stepping
  // that one and frees its own; `data` stays the caller's. Steps on the shared objects give the
  // same bits as on the own ones.
  mjModel* ReleaseModel();
  // the collision midphase on or off (MidphasePaysOff chooses it at construction): the same
  // trajectories either way, for the tests and the benchmark that check it. Takes effect from the
  // next step; Reset() to settle again under it.
  void SetMidphase(bool on);
  void UseData(mjData* data);
  const CourseWorld& world() const { return world_; }
  const SimParams& params() const { return params_; }
  const SensorOptions& sensor_options() const { return sensors_; }
  // the composed MJCF (robot + course) that was compiled.
  const std::string& model_xml() const { return model_xml_; }
  // the last command applied (clipped), normalized.
  const MotorCommand& command() const { return command_; }
  // physics step, s.
  double timestep() const;
  // ids in the compiled model, for tests and rendering.
  int rear_body_id() const { return rear_body_; }
  int front_body_id() const { return front_body_; }
  int foot_body_id(Leg leg) const { return foot_body_[leg]; }
  int joint_id(Motor motor) const { return joint_[motor]; }
  // the penetration depth max(0, -dist) (m) of every contact a foot takes part in, in MuJoCo's
  // contact order: the contacts of the last tick's last substep (found by its mj_step1). The
  // robot's geoms collide only with the terrain (models/amos2.xml), so these are the foot-terrain
  // contacts. `out` is cleared first (it allocates only while it grows).
  void FootPenetrations(std::vector<double>& out) const;

 private:
  void Substep(const MotorCommand& command, SensorFrame& frame);
  // sets frame.trunk_contact[k] to 1 if the rear (k = 0) or front (k = 1) box is in one of the
  // current contacts.
  void AddTrunkContacts(SensorFrame& frame) const;
  // folds the current sensor data (after mj_step1 or mj_forward) into `frame`: each contact and
  // range the larger of its value and the reading (the readings are >= 0, so on a zeroed frame
  // the readings themselves).
  void AddSensorReadings(SensorFrame& frame) const;
  bool CheckState();                 // false (and status set) if the state blew up
  void MarkUnstable(std::string reason);
  void FillEndOfTick(SensorFrame& frame) const;
  void PlaceStanding();

  SimParams params_;
  SensorOptions sensors_;
  CourseWorld world_;
  std::string model_xml_;
  UniqueMjModel model_;
  UniqueMjData data_;
  SensorFrame frame_;
  MotorCommand command_{};
  SimStatus status_ = SimStatus::kOk;
  std::string status_reason_;
  MessageSink sink_;
  int checked_warnings_ = 0;  // warnings already turned into a status
  double weight_ = 0.0;  // N, total robot weight m g

  // indices into the compiled model
  int rear_body_ = -1, front_body_ = -1;
  int root_qpos_ = -1, root_dof_ = -1;                 // freejoint addresses
  std::array<int, kNumMotors> joint_{}, qpos_{}, dof_{}, actuator_{};
  std::array<int, kNumLegs> foot_body_{}, foot_geom_{}, touch_adr_{}, ir_adr_{};
  std::array<int, 2> us_adr_{};
  std::array<int, 2> trunk_geom_{};  // the rear and the front box
  std::vector<char> is_foot_body_;  // per body of the model: 1 for the six feet
};

}  // namespace sarnwalk::sim
