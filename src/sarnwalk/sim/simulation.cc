#include "sarnwalk/sim/simulation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string_view>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/sim/joints.h"
#include "sarnwalk/sim/model_loader.h"
#include "sarnwalk/sim/servo.h"

namespace sarnwalk::sim {
namespace {

int RequireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw UserError("robot model: expected an element named '" + name + "', not found");
  return id;
}

int SensorAdr(const mjModel* m, const std::string& name) {
  return m->sensor_adr[RequireId(m, mjOBJ_SENSOR, name)];
}

// (range - d) / range in [0, 1]; no hit (d < 0) or d >= range -> 0.
double RangeValue(double distance, double range) {
  if (!(distance >= 0.0) || distance >= range) return 0.0;
  return (range - distance) / range;
}

bool AllFinite(const mjtNum* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

Simulation::Simulation(const std::string& robot_xml, const CourseWorld& world,
                       const SimParams& params, const SensorOptions& sensors)
    : params_(params), sensors_(sensors), world_(world) {
  Validate(params_, "sim.");
  InstallMujocoHandlers();
  ScopedMessageSink scope(&sink_);

  model_xml_ = ComposeModelXml(robot_xml, world);
  model_.reset(LoadModelXml(model_xml_));
  mjModel* m = model_.get();
  WriteHeightfields(m, world);
  m->opt.timestep = params_.control_period / params_.substeps;
  SetMidphase(MidphasePaysOff(m));

  rear_body_ = RequireId(m, mjOBJ_BODY, "rear");
  front_body_ = RequireId(m, mjOBJ_BODY, "front");
  const int root = RequireId(m, mjOBJ_JOINT, "root");
  if (m->jnt_type[root] != mjJNT_FREE) throw UserError("robot model: joint 'root' must be free");
  root_qpos_ = m->jnt_qposadr[root];
  root_dof_ = m->jnt_dofadr[root];
  for (int i = 0; i < kNumMotors; ++i) {
    const auto motor = static_cast<Motor>(i);
    const std::string name(kMotorNames[i]);
    joint_[i] = RequireId(m, mjOBJ_JOINT, name);
    qpos_[i] = m->jnt_qposadr[joint_[i]];
    dof_[i] = m->jnt_dofadr[joint_[i]];
    actuator_[i] = RequireId(m, mjOBJ_ACTUATOR, name);
    // the servo (servo.h): damping D(e) is set every step; the damp offset is a frictionloss
    m->dof_damping[dof_[i]] = ServoDamping(SpecOf(motor), 0.0);
    m->dof_frictionloss[dof_[i]] = ServoFrictionloss(SpecOf(motor));
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string name(kLegNames[leg]);
    foot_body_[leg] = RequireId(m, mjOBJ_BODY, name + "_foot");
    foot_geom_[leg] = RequireId(m, mjOBJ_GEOM, name + "_foot");
    touch_adr_[leg] = SensorAdr(m, name + "_touch");
    const int ir = RequireId(m, mjOBJ_SENSOR, name + "_ir");
    ir_adr_[leg] = m->sensor_adr[ir];
    if (!sensors_.leg_ir) m->sensor_type[ir] = mjSENS_USER;  // not cast (SensorOptions)
  }
  us_adr_ = {SensorAdr(m, "FR_us"), SensorAdr(m, "FL_us")};
  trunk_geom_ = {RequireId(m, mjOBJ_GEOM, "rear"), RequireId(m, mjOBJ_GEOM, "front")};
  is_foot_body_.assign(static_cast<size_t>(m->nbody), 0);
  for (int b : foot_body_) is_foot_body_[b] = 1;

  double mass = 0.0;
  for (int b = 0; b < m->nbody; ++b) {
    if (m->body_rootid[b] == rear_body_) mass += m->body_mass[b];
  }
  weight_ = mass * std::abs(m->opt.gravity[2]);
  RequireResolvableStep(m, params_);

  data_.reset(mj_makeData(m));
  if (!data_) throw UserError("MuJoCo: cannot allocate mjData");
  Reset();
}

bool MidphasePaysOff(const mjModel* m) {
  const int first = m->body_geomadr[0];
  for (int g = first; g < first + m->body_geomnum[0]; ++g) {
    if (m->geom_type[g] != mjGEOM_PLANE && m->geom_type[g] != mjGEOM_HFIELD) return true;
  }
  return false;
}

void Simulation::SetMidphase(bool on) {
  if (on) {
    model_->opt.disableflags &= ~mjDSBL_MIDPHASE;
  } else {
    model_->opt.disableflags |= mjDSBL_MIDPHASE;
  }
}

double ShortestTimeConstant(const mjModel* m) {
  double shortest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_solref[2 * g] > 0) shortest = std::min(shortest, m->geom_solref[2 * g]);
  }
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_limited[j] && m->jnt_solref[2 * j] > 0) {
      shortest = std::min(shortest, m->jnt_solref[2 * j]);
    }
  }
  return shortest;
}

void RequireResolvableStep(const mjModel* m, const SimParams& params) {
  const double dt = params.control_period / params.substeps;
  const double tc = ShortestTimeConstant(m);
  if (dt <= tc) return;
  const long needed = static_cast<long>(std::ceil(params.control_period / tc - 1e-9));
  throw UserError("sim: the physics step control_period / substeps = " +
                  FormatNumber(params.control_period) + " / " + std::to_string(params.substeps) +
                  " = " + FormatNumber(dt) + " s is longer than the shortest contact time " +
                  "constant of this world, " + FormatNumber(tc) + " s, where MuJoCo would " +
                  "soften that contact more than twofold; use substeps >= " +
                  std::to_string(needed) + " for this control_period");
}

double Simulation::time() const { return data_->time; }

double Simulation::timestep() const { return model_->opt.timestep; }

void Simulation::FootPenetrations(std::vector<double>& out) const {
  out.clear();
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (is_foot_body_[m->geom_bodyid[con.geom1]] || is_foot_body_[m->geom_bodyid[con.geom2]]) {
      out.push_back(std::max(0.0, -con.dist));
    }
  }
}

void Simulation::PlaceStanding() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  const MotorCommand stand = StandingCommand();
  for (int i = 0; i < kNumMotors; ++i) {
    d->qpos[qpos_[i]] = SpecOf(static_cast<Motor>(i)).ToAngle(stand[i]);
  }
  mjtNum* root = d->qpos + root_qpos_;
  root[0] = world_.start_x;
  root[1] = world_.start_y;
  root[2] = 0.0;
  root[3] = std::cos(0.5 * world_.start_yaw);
  root[4] = 0.0;
  root[5] = 0.0;
  root[6] = std::sin(0.5 * world_.start_yaw);
  mj_kinematics(m, d);
  // lowest point of the foot capsules (local z is the capsule axis) with the body at z = 0
  double lowest = std::numeric_limits<double>::infinity();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int g = foot_geom_[leg];
    const double axis_z = d->geom_xmat[9 * g + 8];
    const double z = d->geom_xpos[3 * g + 2] - std::abs(axis_z) * m->geom_size[3 * g + 1] -
                     m->geom_size[3 * g];
    lowest = std::min(lowest, z);
  }
  constexpr double kDropClearance = 0.002;  // m, feet start this far above the ground
  root[2] = world_.ground_z - lowest + kDropClearance;
  mj_forward(m, d);
}

const SensorFrame& Simulation::Reset() {
  ScopedMessageSink scope(&sink_);
  status_ = SimStatus::kOk;
  status_reason_.clear();
  checked_warnings_ = sink_.warnings;
  frame_ = SensorFrame{};
  try {
    PlaceStanding();
  } catch (const MujocoError& e) {
    MarkUnstable(std::string("MuJoCo error at reset: ") + e.what());
    return frame_;
  }
  command_ = StandingCommand();
  const int settle_ticks =
      static_cast<int>(std::lround(params_.settle_time / params_.control_period));
  for (int t = 0; t < settle_ticks && status_ == SimStatus::kOk; ++t) Step(command_);
  if (status_ != SimStatus::kOk) {
    status_reason_ = "while settling: " + status_reason_;
    return frame_;
  }
  data_->time = 0.0;
  // the first frame: sensors of the settled state
  mj_forward(model_.get(), data_.get());
  frame_ = SensorFrame{};
  AddTrunkContacts(frame_);
  AddSensorReadings(frame_);
  FillEndOfTick(frame_);
  return frame_;
}

void Simulation::MarkUnstable(std::string reason) {
  if (status_ != SimStatus::kOk) return;
  status_ = SimStatus::kUnstable;
  status_reason_ = std::move(reason);
}

bool Simulation::CheckState() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  int data_warnings = 0;
  for (int i = 0; i < mjNWARNING; ++i) data_warnings += d->warning[i].number;
  if (sink_.warnings > checked_warnings_ || data_warnings > 0) {
    checked_warnings_ = sink_.warnings;
    MarkUnstable("MuJoCo warning: " + (sink_.last_warning.empty() ? std::string("(counted in mjData)")
                                                                  : sink_.last_warning));
    return false;
  }
  if (!AllFinite(d->qpos, m->nq) || !AllFinite(d->qvel, m->nv) || !AllFinite(d->qacc, m->nv)) {
    MarkUnstable("non-finite state (NaN or inf in qpos/qvel/qacc) at t = " +
                 FormatNumber(d->time) + " s");
    return false;
  }
  for (int i = 0; i < m->nv; ++i) {
    if (std::abs(d->qvel[i]) > params_.max_velocity) {
      MarkUnstable("velocity blow-up: |qvel[" + std::to_string(i) + "]| = " +
                   FormatNumber(std::abs(d->qvel[i])) + " > " + FormatNumber(params_.max_velocity) +
                   " at t = " + FormatNumber(d->time) + " s");
      return false;
    }
  }
  return true;
}

void Simulation::AddTrunkContacts(SensorFrame& frame) const {
  // robot geoms collide only with the world (models/amos2.xml): a trunk box's contact is with it
  const mjData* d = data_.get();
  for (int c = 0; c < d->ncon; ++c) {
    for (int k = 0; k < 2; ++k) {
      if (d->contact[c].geom1 == trunk_geom_[k] || d->contact[c].geom2 == trunk_geom_[k]) {
        frame.trunk_contact[k] = 1.0;
      }
    }
  }
}

void Simulation::Substep(const MotorCommand& command, SensorFrame& frame) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_step1(m, d);  // kinematics, contacts, sensors of the current state
  AddTrunkContacts(frame);
  AddSensorReadings(frame);
  for (int i = 0; i < kNumMotors; ++i) {
    const JointSpec spec = SpecOf(static_cast<Motor>(i));
    ApplyServo(m, d, qpos_[i], dof_[i], actuator_[i], spec, spec.ToAngle(command[i]));
  }
  mj_step2(m, d);
}

void Simulation::AddSensorReadings(SensorFrame& frame) const {
  const mjtNum* data = data_->sensordata;
  const double full_load = params_.contact_full_load * weight_;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double contact = std::min(1.0, data[touch_adr_[leg]] / full_load);
    frame.foot_contact[leg] = std::max(frame.foot_contact[leg], contact);
    if (sensors_.leg_ir) {
      frame.leg_ir[leg] = std::max(frame.leg_ir[leg], RangeValue(data[ir_adr_[leg]], kLegIrRange));
    }
  }
  for (int i = 0; i < 2; ++i) {
    frame.front_range[i] =
        std::max(frame.front_range[i], RangeValue(data[us_adr_[i]], kFrontRange));
  }
}

void Simulation::FillEndOfTick(SensorFrame& frame) const {
  const mjData* d = data_.get();
  frame.time = d->time;
  for (int i = 0; i < kNumMotors; ++i) {
    frame.joint_angle[i] = SpecOf(static_cast<Motor>(i)).ToNormalized(d->qpos[qpos_[i]]);
  }
  const mjtNum* pos = d->qpos + root_qpos_;
  frame.body_position = {pos[0], pos[1], pos[2]};
  mjtNum r[9];
  mju_quat2Mat(r, pos + 3);  // row-major: r[3*i + j] = world axis i of body axis j
  frame.body_rpy[0] = std::atan2(r[7], r[8]);
  frame.body_rpy[1] = std::asin(std::clamp(r[6], -1.0, 1.0));  // + = body x axis points up
  frame.body_rpy[2] = std::atan2(r[3], r[0]);
}

const SensorFrame& Simulation::Step(const MotorCommand& command) {
  if (status_ != SimStatus::kOk) return frame_;
  ScopedMessageSink scope(&sink_);
  for (int i = 0; i < kNumMotors; ++i) {
    if (!std::isfinite(command[i])) {
      MarkUnstable("non-finite motor command " + std::string(kMotorNames[i]));
      return frame_;
    }
    command_[i] = std::clamp(command[i], -1.0, 1.0);
  }
  SensorFrame frame{};
  try {
    for (int s = 0; s < params_.substeps; ++s) {
      Substep(command_, frame);
      if (!CheckState()) return frame_;
    }
  } catch (const MujocoError& e) {
    MarkUnstable(std::string("MuJoCo error: ") + e.what());
    return frame_;
  }
  FillEndOfTick(frame);
  frame_ = frame;
  return frame_;
}

mjModel* Simulation::ReleaseModel() {
  model_.get_deleter().owner = false;
  return model_.get();
}

void Simulation::UseData(mjData* data) {
  mj_copyData(data, model_.get(), data_.get());
  data_ = UniqueMjData(data, MjDataDeleter{.owner = false});
}

}  // namespace sarnwalk::sim
