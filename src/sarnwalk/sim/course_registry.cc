// The course list: one entry per course, with the defaults a trial on it takes.
#include "sarnwalk/common/error.h"
#include "sarnwalk/common/names.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::sim {

std::unique_ptr<Course> MakeFlatCourse();      // course_flat.cc
std::unique_ptr<Course> MakeGapCourse();       // course_gap.cc
std::unique_ptr<Course> MakeRoughCourse();     // course_rough.cc
std::unique_ptr<Course> MakeObstacleCourse();  // course_obstacle.cc
std::unique_ptr<Course> MakeStairsCourse();    // course_stairs.cc
std::unique_ptr<Course> MakeMixedCourse();     // course_mixed.cc

// Gait and backbone mode: the paper's choice per course (section 4.2). The courses with a goal line
// ahead (gap, obstacle, stairs) hold the start heading (control/heading.h, gain 5 per rad): a robot
// that turns at an edge walks along it and falls in or times out. Chosen on the tuning seeds
// 1000-1002 (`experiment sweep --tuning --trials 3`, gains 0, 2, 5, 10; SARN successes of 3 with
// gain 0 and 5): second gap 0.11 m 1 and 3, 0.15 m 1 and 3; stairs 1 and 3; obstacle 0.10 m 1
// and 3, 0.15 m 3 and 3 (docs/generalization.md). Off on rough ground (its goal is leaving a
// square on any side) and on flat ground.
const std::vector<CourseEntry>& CourseRegistry() {
  static const std::vector<CourseEntry> kCourses = {
      {"flat", &MakeFlatCourse, {.gait = "tetrapod", .backbone = "none"}},
      // caterpillar crosses gaps; the backbone tilts over the gap
      {"gap",
       &MakeGapCourse,
       {.gait = "caterpillar", .backbone = "gap", .sets = {"heading.gain=5"}}},
      // tetrapod for uneven terrain, no backbone control; and stronger searching: the body often
      // rests on a ridge between plateaus with the legs short of the ground. Measured (`sarnwalk
      // run rough --controller adaptive --duration 300`, seeds 1-20, SARN models): 17 of 20
      // leave the patch with 3 deg/unit and limits 45 / 60 deg, 14 of 20 with the built-in
      // defaults (1 deg/unit, 30 / 40 deg). On the stairs these limits break the 0.10 m riser
      // (below), so the stairs course takes the gains only.
      {"rough",
       &MakeRoughCourse,
       {.gait = "tetrapod",
        .backbone = "none",
        .sets = {"reflex.search_ctr_gain=3", "reflex.search_fti_gain=3", "reflex.search_ctr_max=45",
                 "reflex.search_fti_max=60"}}},
      // slow wave gait and reactive backbone control for climbing, and the leveling
      // (control/climbing.h; docs/reflexes.md, "Leveling"): the rear legs push by the nose-up
      // pitch, so the rear body rides over a riser's edge. Chosen on the tuning seeds 1000-1004
      // (14 settings); on the evaluation seeds it raised the 0.15 m obstacle from 7 to 9 of 10,
      // the 0.10 m riser from 6 to 9 and the 0.30 and 0.35 m treads from 0 to 10.
      {"obstacle",
       &MakeObstacleCourse,
       {.gait = "wave", .backbone = "climb", .sets = {"heading.gain=5", "reflex.level_gain=200"}}},
      // and the rough course's searching gain (3 deg per unit, with the built-in 30 / 40 deg
      // limits): on treads shorter than the trunk the belly rests on the nosings, and the front
      // and middle legs found their lower ground only at the end of each stance. Chosen on the
      // tuning seeds 1000-1004 over the stairs families (49 of 55 against 45; with the rough
      // course's 45 / 60 deg limits too, the 0.10 m riser fell to 1 of 5; docs/reflexes.md).
      // And the belly lift (control/belly_lift.h, 60 deg): on treads shorter than the trunk its
      // joint rests on a nosing. Chosen on the tuning seeds 1000-1019 over the stairs families
      // (217 of 220; 30 and 40 deg 214 and 215; at the 0.20 m tread 16, 18, 17 and 20 of 20 with
      // 30, 40, 50 and 60 deg). Not on the obstacle, where 30 deg cost the 0.15 m obstacle (5 of
      // 10 against 8), nor on rough ground (30 deg 149 of 170 against 151, 60 deg 80 of 90
      // against 85; docs/reflexes.md, "Belly lift").
      {"stairs",
       &MakeStairsCourse,
       {.gait = "wave",
        .backbone = "climb",
        .sets = {"heading.gain=5", "reflex.level_gain=200", "reflex.search_ctr_gain=3",
                 "reflex.search_fti_gain=3", "belly.gain=60"}}},
      // every kind of terrain in one run: the wave gait with the climb mode, the one fixed choice
      // that crossed it in 20 of 20 (docs/mixed.md measures each gait with each backbone mode).
      // No leveling: the mixed course's gaps are walked in climb mode too, and when the hind legs
      // step into a gap the trunk pitches nose-up; the leveling's push then tipped it over
      // backwards (the wave gait 14 of 20 with 6 falls against 20 of 20, seeds 1-20).
      {"mixed",
       &MakeMixedCourse,
       {.gait = "wave", .backbone = "climb", .sets = {"heading.gain=5"}}},
  };
  return kCourses;
}

std::string CourseNames() { return JoinNames(CourseRegistry()); }

const CourseEntry& FindCourse(std::string_view name) {
  return FindByName(CourseRegistry(), name, "course");
}

std::unique_ptr<Course> MakeCourse(std::string_view name) { return FindCourse(name).make(); }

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
