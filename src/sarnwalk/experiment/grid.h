#pragma once
// `experiment sweep`: a general parameter sweep on one course. Its grid is a list of axes, each
//     KEY=v1,v2,...
// where KEY is a trial key (the keys of --set, e.g. reflex.rule or cpg... as `run COURSE
// --show-config` lists them; also controller, forward_model and gait) or a course parameter
// written course.NAME (the names of --param, e.g. course.width; no trial key starts with
// "course."). The trials are the cross product of the axes (the first axis varies slowest), N
// seeds (1..N) per point; each point is a condition whose labels are the grid's keys with the
// point's values. Every trial starts from the course's defaults with --config and --set, runs the
// adaptive controller with the default forward models (unless the grid sets controller or
// forward_model), ends at the goal line and lasts --duration s (kGridSweepDuration by default).
//
// Refused before any trial runs (UserError naming the value): an axis without '=' or values, an
// empty or repeated value, a value with characters other than letters, digits and "._+-" (they
// make the trial ids, which are file names), a repeated key, a key the sweep sets itself (course,
// seed, duration, stop_at_goal), a key also given by --set or --param, and (when the plan is
// checked) an unknown key or a value out of its range.
#include <string>
#include <vector>

#include "sarnwalk/experiment/experiments.h"

namespace sarnwalk::experiment {

inline constexpr double kGridSweepDuration = 120.0;  // s per trial unless --duration is given

struct GridAxis {
  std::string key;                  // as given: "reflex.rule", "course.width"
  bool course = false;              // a course parameter (key "course.NAME")
  std::string name;                 // the trial key, or the course parameter's NAME
  std::vector<std::string> values;  // in the order given
};

// the axes of `specs` (each "KEY=v1,v2,..."); throws UserError as above. `sets` and
// `course_params` (the --set and --param assignments) must not name a key of the grid.
std::vector<GridAxis> ParseGrid(const std::vector<std::string>& specs,
                                const std::vector<std::string>& sets,
                                const std::vector<std::string>& course_params);

// every point of the cross product of `axes` (one value per axis, in axis order), the first axis
// varying slowest; one empty point for no axes.
std::vector<std::vector<std::string>> GridPoints(const std::vector<GridAxis>& axes);

// the sweep's plan (ExperimentEntry::plan): --course required, see above. Trial ids are
// "<course>_<key>=<value>_..._<seed>".
std::vector<SweepTrial> PlanGridSweep(const ExperimentParams& e, const ModelProvider& models);

// the sweep's condition labels (ExperimentEntry::labels_of): the grid's keys.
std::vector<std::string> GridLabels(const ExperimentParams& e);

}  // namespace sarnwalk::experiment
