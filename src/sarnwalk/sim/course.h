#pragma once
// Test courses: a registry of named terrains (one list, looked up by name). A course has named
// parameters (units, defaults, ranges; set with `--param name=value`) and builds the MJCF world
// around the robot (world.h): terrain geoms, start pose and the goal line a run must cross. Its
// registry entry also holds what a trial on it uses unless told otherwise (CourseDefaults).
//
// Conventions shared by all courses: the robot (rear-body centre) starts at x = 0, y = 0, walking
// toward +x; the base floor is the plane z = 0; every terrain geom takes its contact parameters
// from elasticity.h (`elasticity`, `friction`, common to every course). Courses with random
// terrain draw it from the seed passed to Build(), so a seed gives one terrain on every machine.
//
// Adding a course: one new file course_<name>.cc defining Make<Name>Course() (a Params struct with
// Visit and a Build function, see course_flat.cc), and one entry in course_registry.cc.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/common/params.h"
#include "sarnwalk/sim/elasticity.h"
#include "sarnwalk/sim/world.h"

namespace sarnwalk::sim {

// contact properties of all terrain of a course.
struct GroundParams {
  double elasticity = 1.0;       // 1 = hard, 5 = moderately, 10 = highly elastic (elasticity.h)
  double friction = 1.0;         // sliding friction coefficient of the terrain
  double layer = kElasticLayer;  // m, elastic layer over a rigid base (elasticity.h)

  template <class V>
  void Visit(V& v) {
    v("elasticity", elasticity,
      {.unit = "",
       .lo = 1.0,
       .hi = kMaxElasticity,
       .doc = "ground elasticity: 1 hard, 5 moderately, 10 highly elastic (softer, springier)"});
    v("friction", friction,
      {.unit = "", .lo = 0.05, .hi = 5.0, .doc = "sliding friction of the terrain"});
    v("layer", layer,
      {.unit = "m",
       .lo = 0.0,
       .hi = 1.0,
       .doc = "elastic ground: thickness of the elastic layer over a rigid base (0 = no base)"});
  }
};

class Course {
 public:
  virtual ~Course() = default;
  virtual std::string_view name() const = 0;
  virtual std::string_view doc() const = 0;
  // the parameters as a flat field list (pointers into this course; valid while it lives).
  virtual std::vector<FieldRef> Fields() = 0;
  // the world for the current parameters; `seed` drives random terrain (ignored by fixed ones).
  virtual CourseWorld Build(std::uint64_t seed) const = 0;
  // checks what the single ranges cannot (e.g. the rough course's amount of work); throws
  // UserError naming the values. MakeCourse calls it.
  virtual void CheckTogether() const {}
};

// a course made of a Params struct (with Visit) and a build function.
template <class P>
class ParamCourse final : public Course {
 public:
  using BuildFn = CourseWorld (*)(const P&, std::uint64_t seed);
  ParamCourse(std::string_view name, std::string_view doc, BuildFn build)
      : name_(name), doc_(doc), build_(build) {}
  std::string_view name() const override { return name_; }
  std::string_view doc() const override { return doc_; }
  std::vector<FieldRef> Fields() override { return Flatten(params_); }
  CourseWorld Build(std::uint64_t seed) const override { return build_(params_, seed); }
  void CheckTogether() const override {
    if constexpr (requires { params_.CheckTogether(); }) params_.CheckTogether();
  }
  P& params() { return params_; }

 private:
  std::string_view name_, doc_;
  BuildFn build_;
  P params_;
};

// what a trial on a course uses unless its own parameters say otherwise: the gait and the adaptive
// controller's backbone mode, as the paper chose them per course, and defaults of trial parameters
// of this project's own, measured per course. Applied in experiment/trial.h only: the sets by
// TrialDefaultsFor, the gait and the backbone mode by ResolveTrial.
struct CourseDefaults {
  std::string_view gait;      // a gait of the gait table (neural/gaits.h)
  std::string_view backbone;  // backbone mode of the adaptive controller: none, gap or climb
  // "section.key=value" trial-parameter defaults, applied to the trial's built-in defaults before
  // a config file and --set (which override them; shown by `run COURSE --show-config`)
  std::vector<std::string_view> sets;
};

// one entry of the course list.
struct CourseEntry {
  std::string_view name;
  std::unique_ptr<Course> (*make)();
  CourseDefaults defaults;
};

// every course, in listing order.
const std::vector<CourseEntry>& CourseRegistry();
// "flat, gap, rough, obstacle, stairs".
std::string CourseNames();
// the entry of a course; throws UserError listing the valid names.
const CourseEntry& FindCourse(std::string_view name);
// a course with default parameters; throws UserError listing the valid names.
std::unique_ptr<Course> MakeCourse(std::string_view name);
// a course with "name=value" assignments applied and every range checked; throws UserError for an
// unknown course (listing the courses), an unknown parameter (listing the course's parameters) or
// a value out of range (naming the range).
std::unique_ptr<Course> MakeCourse(std::string_view name, const std::vector<std::string>& params);

}  // namespace sarnwalk::sim
