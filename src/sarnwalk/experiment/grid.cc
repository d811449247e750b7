#include "sarnwalk/experiment/grid.h"

#include <map>
#include <set>

#include "sarnwalk/common/error.h"
#include "sarnwalk/control/controller.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::experiment {
namespace {

constexpr std::string_view kCoursePrefix = "course.";

// the name before '=' of an assignment ("" if it has none).
std::string NameOf(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  return eq == std::string::npos ? std::string() : assignment.substr(0, eq);
}

std::vector<std::string> SplitValues(const std::string& key, const std::string& list) {
  std::vector<std::string> values;
  std::set<std::string> seen;
  size_t start = 0;
  while (true) {
    const size_t comma = list.find(',', start);
    const std::string v = list.substr(start, comma == std::string::npos ? comma : comma - start);
    if (v.empty() || v.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789._+-") != std::string::npos) {
      throw UserError("--grid " + key + ": value '" + v +
                      "' must be a non-empty word of letters, digits and ._+- (values are "
                      "separated by ',')");
    }
    if (!seen.insert(v).second) throw UserError("--grid " + key + ": value '" + v + "' repeated");
    values.push_back(v);
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

// one axis "KEY=v1,v2,...", checked on its own.
GridAxis ParseAxis(const std::string& spec) {
  const std::string key = NameOf(spec);
  if (key.empty()) {
    throw UserError("--grid '" + spec + "' must be KEY=v1,v2,... (a trial key, or course.NAME)");
  }
  GridAxis axis;
  axis.key = key;
  axis.course = key.rfind(kCoursePrefix, 0) == 0;
  axis.name = axis.course ? key.substr(kCoursePrefix.size()) : key;
  static const std::set<std::string> kOwn = {"course", "seed", "duration", "stop_at_goal"};
  if (axis.name.empty() || (!axis.course && kOwn.count(key))) {
    throw UserError("--grid key '" + key +
                    "' cannot be swept: the sweep sets course (--course), seed (--trials), "
                    "duration (--duration) and stop_at_goal itself");
  }
  axis.values = SplitValues(key, spec.substr(key.size() + 1));
  return axis;
}

// the trial-key assignments and the course-parameter assignments of `point`.
std::pair<std::vector<std::string>, std::vector<std::string>> Assignments(
    const std::vector<GridAxis>& axes, const std::vector<std::string>& point) {
  std::pair<std::vector<std::string>, std::vector<std::string>> out;
  for (size_t a = 0; a < axes.size(); ++a) {
    (axes[a].course ? out.second : out.first).push_back(axes[a].name + "=" + point[a]);
  }
  return out;
}

}  // namespace

std::vector<GridAxis> ParseGrid(const std::vector<std::string>& specs,
                                const std::vector<std::string>& sets,
                                const std::vector<std::string>& course_params) {
  std::vector<GridAxis> axes;
  std::set<std::string> keys;
  for (const std::string& spec : specs) {
    GridAxis axis = ParseAxis(spec);
    if (!keys.insert(axis.key).second) throw UserError("--grid key '" + axis.key + "' repeated");
    for (const std::string& given : axis.course ? course_params : sets) {
      if (NameOf(given) == axis.name) {
        throw UserError("--grid key '" + axis.key + "' is also given by " +
                        (axis.course ? "--param " : "--set ") + given + ": give it in one place");
      }
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::vector<std::vector<std::string>> GridPoints(const std::vector<GridAxis>& axes) {
  std::vector<std::vector<std::string>> points = {{}};
  for (const GridAxis& axis : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& point : points) {
      for (const std::string& v : axis.values) {
        next.push_back(point);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::vector<SweepTrial> PlanGridSweep(const ExperimentParams& e, const ModelProvider& models) {
  if (e.course.empty()) {
    throw UserError("experiment sweep needs --course (one of " + sim::CourseNames() + ")");
  }
  const std::vector<GridAxis> axes = ParseGrid(e.grid, e.sets, e.course_params);
  TrialParams base = ExperimentTrialDefaults(e.course, e);
  base.controller = "adaptive";
  base.duration = e.duration > 0 ? e.duration : kGridSweepDuration;
  base.stop_at_goal = true;
  std::vector<SweepTrial> out;
  for (const auto& point : GridPoints(axes)) {
    const auto [sets, course_params] = Assignments(axes, point);
    std::string id = e.course;
    std::map<std::string, std::string> labels;
    for (size_t a = 0; a < axes.size(); ++a) {
      id += "_" + axes[a].key + "=" + point[a];
      labels[axes[a].key] = point[a];
    }
    TrialParams p = base;
    io::Configure(p, "", sets);
    const std::vector<std::string> all_course_params = WithCourseParams(course_params, e);
    const bool needs_models = control::FindController(p.controller).forward_models &&
                              p.forward_model != forward_model::kNoForwardModel;
    const auto point_models = needs_models ? models(p.forward_model) : nullptr;
    for (int seed : TrialSeeds(e)) {
      SweepTrial t;
      t.id = id + "_" + std::to_string(seed);
      t.labels = labels;
      t.params = p;
      t.params.seed = static_cast<std::uint64_t>(seed);
      t.params.course_params = all_course_params;
      t.params.models = point_models;
      out.push_back(std::move(t));
    }
  }
  return out;
}

std::vector<std::string> GridLabels(const ExperimentParams& e) {
  std::vector<std::string> labels;
  for (const GridAxis& axis : ParseGrid(e.grid, e.sets, e.course_params))
    labels.push_back(axis.key);
  return labels;
}

}  // namespace sarnwalk::experiment
