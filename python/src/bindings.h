#pragma once
// The compiled core of the Python package (sarnwalk._core): thin nanobind wrappers around the
// library the CLI is made of. Parameters come in as "path=value" assignments (the CLI's --set
// syntax) and are applied to the parameter structs' field lists, so ranges and messages are the
// CLI's; UserError reaches Python as ValueError.
#include <nanobind/nanobind.h>

#include <string>
#include <vector>

#include "sarnwalk/common/params.h"

namespace sarnwalk::python {

namespace nb = nanobind;

// a field list as a Python list of dicts: path, kind, value (text), unit, range, doc, choices.
nb::list FieldList(const std::vector<FieldRef>& fields);
template <class T>
nb::list FieldsOf(T params) {
  return FieldList(Flatten(params));
}

// the reservoir: class Sarn, benchmarks and their data (reservoir_py.cc).
void BindReservoir(nb::module_& m);
// trials, training, model files, experiments, courses (trial_py.cc).
void BindTrial(nb::module_& m);
// a trial stepped one control tick at a time, its MuJoCo objects shared (stepper_py.cc).
void BindStepper(nb::module_& m);

}  // namespace sarnwalk::python
