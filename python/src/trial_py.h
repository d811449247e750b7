#pragma once
// What the trial bindings share: a trial as the CLI's `run` resolves it.
#include <memory>
#include <string>
#include <vector>

#include "sarnwalk/experiment/trial.h"

namespace sarnwalk::python {

// the forward models of the six legs, as Python holds them (sarnwalk.Models).
struct ModelSet {
  std::shared_ptr<const forward_model::LegModels> models;  // nullptr: none
};

// a trial as `sarnwalk run COURSE --param ... --config FILE --set ... --model FILE` makes it.
struct TrialSpec {
  std::string course;
  std::vector<std::string> course_params;  // "name=value"
  std::string config_file;                 // TOML ("" = none)
  std::vector<std::string> sets;           // "section.key=value", after the config file
  ModelSet models;                         // the forward models, or none: model_path
  std::string model_path;                  // a model file, "" = the cached default models
  bool record = false;                     // keep the per-tick series
};

// the course's trial defaults, the config file and assignments, resolved (ResolveTrial), with the
// forward models it needs (given, loaded from model_path or the default cache, trained first if
// there is none); the CLI's `run` in the same order.
experiment::ResolvedTrial PrepareTrial(const TrialSpec& spec, const std::string& robot_xml);

}  // namespace sarnwalk::python
