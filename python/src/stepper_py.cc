// sarnwalk._core.Trial: one trial stepped a control tick at a time (experiment/trial.h TrialRun),
// for the Gymnasium environments and the live viewer. Its MuJoCo model and data can be shared
// with MuJoCo's Python package: share() hands the compiled model to a Python MjModel (which owns
// it from then on) and steps a Python MjData of it, so the viewer and the renderer show the very
// state the controller steps, without copying it each frame.
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstdint>
#include <memory>

#include "bindings.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/control/adaptive_controller.h"
#include "trial_py.h"

namespace sarnwalk::python {
namespace {

// the observation: joint angles (19), foot contacts (6), body roll, pitch, yaw (3), front range
// sensors (2), leg infrared sensors (6), trunk contacts (2: rear, front).
constexpr size_t kObservationSize = size_t{kNumMotors} + 3 + 2 + 2 * size_t{kNumLegs} + 2;

using Observation = nb::ndarray<double, nb::numpy, nb::shape<kObservationSize>, nb::c_contig>;
using Command = nb::ndarray<const double, nb::shape<kNumMotors>, nb::c_contig>;

// how a tick ended the trial (or not), for Python: 0 running, 1 time is up (this was the last
// tick), 2 fell, 3 unstable, 4 goal reached (with stop_at_goal).
int Outcome(bool running, const experiment::TrialRun& run) {
  if (running) return run.ticks() < run.max_ticks() ? 0 : 1;
  const experiment::TrialResult r = run.Summary();
  if (r.status != "ok") return 3;
  if (r.fell) return 2;
  if (run.ticks() >= run.max_ticks()) return 1;
  return 4;
}

class Trial {
 public:
  Trial(const TrialSpec& spec, const std::string& robot_xml)
      : robot_xml_(robot_xml), trial_(PrepareTrial(spec, robot_xml)) {
    if (trial_.needs_models() && trial_.controller.forward_models == nullptr) {
      throw UserError("the adaptive controller needs trained forward models");
    }
    run_ = std::make_unique<experiment::TrialRun>(trial_, robot_xml_, hooks_);
  }

  // one tick of the controller; the observation after it into `obs`.
  int Step(Observation obs) {
    const bool running = run_->Tick();
    Observe(obs);
    return Outcome(running, *run_);
  }
  // one tick with the 19 motor commands (normalized, clipped to [-1, 1] by the simulation).
  int StepMotors(Command command, Observation obs) {
    MotorCommand c;
    std::copy(command.data(), command.data() + kNumMotors, c.begin());
    const bool running = run_->TickWith(c);
    Observe(obs);
    return Outcome(running, *run_);
  }
  // one tick of the adaptive controller with its MI and reflex gain set first.
  int StepModulated(double mi, double reflex_gain, Observation obs) {
    Adaptive().Modulate(mi, reflex_gain);
    return Step(obs);
  }
  // the adaptive controller's CPG MI now (the gait's until modulated).
  double Mi() { return Adaptive().network().mi(); }
  // the rest of the trial in the C++ loop (RunTrial's `while (run.Tick())`); the ticks run.
  long RunToEnd() {
    const long start = run_->ticks();
    {
      nb::gil_scoped_release release;
      while (run_->Tick()) {
      }
    }
    return run_->ticks() - start;
  }
  void Observe(Observation obs) const {
    const SensorFrame& f = run_->frame();
    double* o = obs.data();
    o = std::copy(f.joint_angle.begin(), f.joint_angle.end(), o);
    o = std::copy(f.foot_contact.begin(), f.foot_contact.end(), o);
    o = std::copy(f.body_rpy.begin(), f.body_rpy.end(), o);
    o = std::copy(f.front_range.begin(), f.front_range.end(), o);
    o = std::copy(f.leg_ir.begin(), f.leg_ir.end(), o);
    std::copy(f.trunk_contact.begin(), f.trunk_contact.end(), o);
  }

  control::AdaptiveController& Adaptive() {
    auto* adaptive = dynamic_cast<control::AdaptiveController*>(&run_->controller());
    if (adaptive == nullptr) {
      throw UserError("modulation needs the adaptive controller, got '" +
                      std::string(run_->controller().name()) + "'");
    }
    return *adaptive;
  }

  // hands the model over to Python's MjModel._from_model_ptr (once); its address.
  std::uintptr_t ReleaseModel() {
    if (model_released_) throw UserError("the model was handed over already");
    model_released_ = true;
    return reinterpret_cast<std::uintptr_t>(run_->sim().ReleaseModel());
  }
  // steps `data_address` (a Python MjData of the released model) from now on; `model` and `data`
  // (the Python objects) are kept alive as long as this trial.
  void UseData(nb::object model, nb::object data, std::uintptr_t data_address) {
    if (!model_released_) throw UserError("release the model first");
    model_ = std::move(model);
    data_ = std::move(data);
    run_->sim().UseData(reinterpret_cast<mjData*>(data_address));
  }

  std::string SummaryJson() const { return experiment::SummaryJson(trial_, run_->Summary()); }
  double time() const { return run_->frame().time; }
  std::vector<double> position() const {
    const auto& p = run_->frame().body_position;
    return {p[0], p[1], p[2]};
  }
  long ticks() const { return run_->ticks(); }
  long max_ticks() const { return run_->max_ticks(); }
  double goal_x() const { return run_->world().goal_x; }
  double control_period() const { return trial_.params.sim.control_period; }
  int rear_body_id() const { return run_->sim().rear_body_id(); }
  std::vector<double> command() const {
    const MotorCommand& c = run_->sim().command();
    return {c.begin(), c.end()};
  }

 private:
  // the Python MjModel and MjData first: destroyed after the run that steps them
  nb::object model_, data_;
  std::string robot_xml_;
  experiment::ResolvedTrial trial_;
  experiment::TrialHooks hooks_;
  bool model_released_ = false;
  std::unique_ptr<experiment::TrialRun> run_;
};

}  // namespace

void BindStepper(nb::module_& m) {
  using nb::arg;
  m.attr("OBSERVATION_SIZE") = kObservationSize;
  nb::class_<Trial>(m, "Trial")
      .def(nb::init<const TrialSpec&, const std::string&>(), arg("spec"), arg("robot_xml"))
      .def("step", &Trial::Step, arg("obs"))
      .def("step_motors", &Trial::StepMotors, arg("command"), arg("obs"))
      .def("step_modulated", &Trial::StepModulated, arg("mi"), arg("reflex_gain"), arg("obs"))
      .def("observe", &Trial::Observe, arg("obs"))
      .def("run_to_end", &Trial::RunToEnd)
      .def("release_model", &Trial::ReleaseModel)
      .def("use_data", &Trial::UseData, arg("model"), arg("data"), arg("data_address"))
      .def("summary_json", &Trial::SummaryJson)
      .def_prop_ro("mi", &Trial::Mi)
      .def_prop_ro("time", &Trial::time)
      .def_prop_ro("position", &Trial::position)
      .def_prop_ro("ticks", &Trial::ticks)
      .def_prop_ro("max_ticks", &Trial::max_ticks)
      .def_prop_ro("goal_x", &Trial::goal_x)
      .def_prop_ro("control_period", &Trial::control_period)
      .def_prop_ro("rear_body_id", &Trial::rear_body_id)
      .def_prop_ro("command", &Trial::command);
}

}  // namespace sarnwalk::python
