// The course list: one line per course (STYLE.md item 11).
#include "sarnwalk/common/error.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::sim {

std::unique_ptr<Course> MakeFlatCourse();      // course_flat.cc
std::unique_ptr<Course> MakeGapCourse();       // course_gap.cc
std::unique_ptr<Course> MakeRoughCourse();     // course_rough.cc
std::unique_ptr<Course> MakeObstacleCourse();  // course_obstacle.cc
std::unique_ptr<Course> MakeStairsCourse();    // course_stairs.cc

const std::vector<CourseEntry>& CourseRegistry() {
  static const std::vector<CourseEntry> kCourses = {
      {"flat", &MakeFlatCourse},         {"gap", &MakeGapCourse},       {"rough", &MakeRoughCourse},
      {"obstacle", &MakeObstacleCourse}, {"stairs", &MakeStairsCourse},
  };
  return kCourses;
}

std::string CourseNames() {
  std::string s;
  for (const auto& c : CourseRegistry()) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

std::unique_ptr<Course> MakeCourse(std::string_view name) {
  for (const auto& c : CourseRegistry()) {
    if (c.name == name) return c.make();
  }
  throw UserError("unknown course '" + std::string(name) + "'; valid: " + CourseNames());
}

std::unique_ptr<Course> MakeCourse(std::string_view name, const std::vector<std::string>& params) {
  auto course = MakeCourse(name);
  auto fields = course->Fields();
  try {
    for (const auto& p : params) ApplyAssignment(fields, p);
    CheckFields(fields);
    course->CheckTogether();
  } catch (const UserError& e) {
    throw UserError("course '" + std::string(name) + "': " + e.what());
  }
  return course;
}

}  // namespace sarnwalk::sim
