// sarnwalk._core: the module, the error translation and the field lists.
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/experiment/training.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/reservoir/benchmarks.h"
#include "sarnwalk/reservoir/sarn.h"
#include "sarnwalk/sim/course.h"
#include "sarnwalk/version.h"

namespace sarnwalk::python {

namespace {

constexpr const char* kKindNames[] = {"float", "int", "int", "bool", "str"};

// the field list of a parameter struct named by `what`: "trial:<course>", "course:<name>", "sarn",
// "benchmark", "pretrain", "training", "experiment".
nb::list Fields(const std::string& what) {
  if (what.starts_with("trial:")) return FieldsOf(experiment::TrialDefaultsFor(what.substr(6)));
  if (what.starts_with("course:")) return FieldList(sim::MakeCourse(what.substr(7))->Fields());
  if (what == "sarn") return FieldsOf(reservoir::SarnParams{});
  if (what == "benchmark") return FieldsOf(reservoir::BenchmarkParams{});
  if (what == "pretrain") return FieldsOf(reservoir::PretrainParams{});
  if (what == "training") return FieldsOf(experiment::TrainingParams{});
  if (what == "experiment") return FieldsOf(experiment::ExperimentParams{});
  throw UserError("unknown field list '" + what +
                  "'; valid: trial:<course>, course:<course>, sarn, benchmark, pretrain, "
                  "training, experiment");
}

}  // namespace

nb::list FieldList(const std::vector<FieldRef>& fields) {
  nb::list out;
  for (const FieldRef& f : fields) {
    nb::dict d;
    d["path"] = f.path;
    d["kind"] = kKindNames[static_cast<int>(f.kind)];
    d["value"] = f.ValueText();
    d["unit"] = f.unit;
    d["range"] = f.RangeText();
    d["doc"] = f.doc;
    d["choices"] = f.choices;
    out.append(d);
  }
  return out;
}

}  // namespace sarnwalk::python

NB_MODULE(_core, m) {
  namespace nb = nanobind;
  m.doc() = "sarnwalk's compiled core (the library of the sarnwalk CLI)";
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const sarnwalk::UserError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.attr("__version__") = sarnwalk::kVersion;
  m.attr("__commit__") = sarnwalk::kCommit;
  m.def("fields", &sarnwalk::python::Fields, nb::arg("what"),
        "the parameter list of a struct: path, kind, value, unit, range, doc, choices");
  sarnwalk::python::BindReservoir(m);
  sarnwalk::python::BindTrial(m);
  sarnwalk::python::BindStepper(m);
}
