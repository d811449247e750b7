// sarnwalk._core: trials (experiment/trial.h) with their summary and per-tick series, the forward
// models' training (experiment/training.h) and files (forward_model/model_file.h), the
// experiments (experiment/experiments.h) and the courses (sim/course.h).
#include "trial_py.h"

#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <iostream>
#include <map>
#include <mutex>

#include "bindings.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/experiment/model_cache.h"
#include "sarnwalk/experiment/training.h"
#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/io/files.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::python {

namespace {

const forward_model::LegModels& Get(const ModelSet& s) {
  if (!s.models) throw UserError("the model set is empty");
  return *s.models;
}

void Say(const std::string& line) { std::cerr << line << "\n"; }

// a table's rows as a float64 numpy array (rows x columns), one copy.
nb::ndarray<nb::numpy, double> TableArray(const io::Table& table) {
  const size_t rows = table.rows.size(), cols = table.columns.size();
  auto* data = new double[rows * cols];
  for (size_t r = 0; r < rows; ++r) {
    std::copy(table.rows[r].begin(), table.rows[r].end(), data + r * cols);
  }
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return nb::ndarray<nb::numpy, double>(data, {rows, cols}, owner);
}

nb::dict TableDict(const io::Table& table) {
  nb::dict d;
  d["columns"] = table.columns;
  d["rows"] = TableArray(table);
  return d;
}

// {"summary": the JSON text of `run`, "series": {columns, rows}, "dictionary": columns.csv text}
nb::dict RunTrial(const TrialSpec& spec, const std::string& robot_xml) {
  const experiment::ResolvedTrial trial = PrepareTrial(spec, robot_xml);
  experiment::TrialResult result;
  {
    nb::gil_scoped_release release;
    result = experiment::RunTrial(trial, robot_xml);
  }
  nb::dict d;
  d["summary"] = experiment::SummaryJson(trial, result);
  d["series"] = TableDict(result.series);
  d["dictionary"] = experiment::DictionaryCsv(result.series_dictionary);
  return d;
}

ModelSet LoadModels(const std::string& path) {
  return {std::make_shared<const forward_model::LegModels>(
      forward_model::DeserializeLegModels(io::ReadFile(path), path))};
}

// trains as `sarnwalk train` does: {"status", "reason", "models" (if ok), "mse", "weight_change"
// (legs x gaits), "series" (training.csv)}.
nb::dict Train(const std::vector<std::string>& sets, const std::string& robot_xml) {
  experiment::TrainingParams p;
  io::Configure(p, {}, sets);
  experiment::ValidateTraining(p);
  experiment::TrainingResult r;
  {
    nb::gil_scoped_release release;
    r = experiment::TrainForwardModels(p, robot_xml);
  }
  nb::dict d;
  d["status"] = r.status;
  d["reason"] = r.reason;
  std::vector<std::vector<double>> mse, change;
  for (int l = 0; l < kNumLegs; ++l) {
    mse.emplace_back(r.mse[l].begin(), r.mse[l].end());
    change.emplace_back(r.weight_change[l].begin(), r.weight_change[l].end());
  }
  d["mse"] = mse;
  d["weight_change"] = change;
  d["series"] = TableDict(r.series);
  if (r.status == "ok") {
    d["models"] = ModelSet{std::make_shared<const forward_model::LegModels>(std::move(r.models))};
  }
  return d;
}

// runs an experiment as `sarnwalk experiment NAME --out DIR` does (records in DIR/records, reused
// when there); {"trials_csv", "conditions_json"}.
nb::dict RunExperiment(const std::string& name, int trials, int jobs, double duration,
                       const std::vector<std::string>& sets,
                       const std::vector<std::string>& course_params, const std::string& out,
                       const std::string& robot_xml) {
  const auto& entry = experiment::FindExperiment(name);
  experiment::ExperimentParams params;
  params.trials = trials > 0 ? trials : entry.default_trials;
  params.jobs = jobs;
  params.duration = duration;
  params.sets = sets;
  params.course_params = course_params;
  Validate(params);
  std::map<std::string, std::shared_ptr<const forward_model::LegModels>> cache;
  std::mutex mutex;
  const experiment::ModelProvider models = [&](const std::string& kind) {
    std::lock_guard lock(mutex);
    auto& m = cache[kind];
    if (!m) m = experiment::LoadOrTrainModels(kind, "", robot_xml, Say);
    return m;
  };
  experiment::ExperimentResult r;
  {
    nb::gil_scoped_release release;
    const std::filesystem::path records = out.empty() ? "" : std::filesystem::path(out) / "records";
    r = experiment::RunExperiment(entry, params, models, robot_xml, {records, {}});
  }
  nb::dict d;
  d["trials_csv"] = experiment::TrialsCsv(r);
  d["conditions_json"] = experiment::ConditionsJson(r);
  return d;
}

nb::list Experiments() {
  nb::list out;
  for (const auto& e : experiment::ExperimentRegistry()) {
    nb::dict d;
    d["name"] = std::string(e.name);
    d["doc"] = std::string(e.doc);
    d["default_trials"] = e.default_trials;
    out.append(d);
  }
  return out;
}

nb::list Courses() {
  nb::list out;
  for (const auto& c : sim::CourseRegistry()) {
    const auto course = c.make();
    nb::dict d;
    d["name"] = std::string(c.name);
    d["doc"] = std::string(course->doc());
    d["gait"] = std::string(c.defaults.gait);
    d["backbone"] = std::string(c.defaults.backbone);
    d["params"] = FieldList(course->Fields());
    out.append(d);
  }
  return out;
}

}  // namespace

experiment::ResolvedTrial PrepareTrial(const TrialSpec& spec, const std::string& robot_xml) {
  experiment::TrialParams p = experiment::TrialDefaultsFor(spec.course);
  io::Configure(p, spec.config_file, spec.sets);
  p.course = spec.course;
  p.course_params = spec.course_params;
  p.record_series = spec.record;
  experiment::ResolvedTrial trial = experiment::ResolveTrial(p);
  if (trial.needs_models()) {
    nb::gil_scoped_release release;
    trial.UseModels(spec.models.models ? spec.models.models
                                       : experiment::LoadOrTrainModels(
                                             p.forward_model, spec.model_path, robot_xml, Say));
  }
  return trial;
}

void BindTrial(nb::module_& m) {
  using nb::arg;
  nb::class_<ModelSet>(m, "ModelSet")
      .def(nb::init<>())
      .def_prop_ro("empty", [](const ModelSet& s) { return !s.models; })
      .def_static("load", &LoadModels, arg("path"))
      .def_static("from_json",
                  [](const std::string& text) {
                    return ModelSet{std::make_shared<const forward_model::LegModels>(
                        forward_model::DeserializeLegModels(text, "text"))};
                  })
      .def("to_json", [](const ModelSet& s) { return forward_model::SerializeLegModels(Get(s)); })
      .def("save",
           [](const ModelSet& s, const std::string& path) {
             io::WriteFileAtomic(path, forward_model::SerializeLegModels(Get(s)));
           })
      .def_prop_ro("kind", [](const ModelSet& s) { return std::string(Get(s)[0]->name()); });
  nb::class_<TrialSpec>(m, "TrialSpec")
      .def(nb::init<>())
      .def_rw("course", &TrialSpec::course)
      .def_rw("course_params", &TrialSpec::course_params)
      .def_rw("config_file", &TrialSpec::config_file)
      .def_rw("sets", &TrialSpec::sets)
      .def_rw("model_path", &TrialSpec::model_path)
      .def_rw("record", &TrialSpec::record)
      .def_rw("models", &TrialSpec::models);
  m.def("run_trial", &RunTrial, arg("spec"), arg("robot_xml"));
  m.def("train", &Train, arg("sets"), arg("robot_xml"));
  m.def(
      "default_models",
      [](const std::string& kind, const std::string& robot_xml) {
        nb::gil_scoped_release release;
        return ModelSet{experiment::LoadOrTrainModels(kind, "", robot_xml, Say)};
      },
      arg("kind"), arg("robot_xml"));
  m.def("run_experiment", &RunExperiment, arg("name"), arg("trials"), arg("jobs"), arg("duration"),
        arg("sets"), arg("course_params"), arg("out"), arg("robot_xml"));
  m.def("experiments", &Experiments);
  m.def("courses", &Courses);
  m.def(
      "series_columns",
      [](const TrialSpec& spec, const std::string& robot_xml) {
        return experiment::SeriesColumns(PrepareTrial(spec, robot_xml));
      },
      arg("spec"), arg("robot_xml"));
}

}  // namespace sarnwalk::python
