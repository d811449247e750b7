#pragma once
// Robot + course -> one compiled mjModel, all in memory (MuJoCo's virtual file system, no temp files).
//
// models/amos2.xml holds the robot only and two marker comments, <!-- COURSE_ASSET --> inside
// <asset> and <!-- COURSE_WORLDBODY --> inside <worldbody>; ComposeModelXml replaces them with the
// course's asset_xml and worldbody_xml (sim/world.h). The composed text is kept by the caller, since
// MuJoCo's mj_saveLastXML saves whatever XML was parsed last in the process.
#include <string>

#include <mujoco/mujoco.h>

#include "sarnwalk/sim/world.h"

namespace sarnwalk::sim {

inline constexpr char kCourseAssetMarker[] = "<!-- COURSE_ASSET -->";
inline constexpr char kCourseWorldbodyMarker[] = "<!-- COURSE_WORLDBODY -->";

// the robot XML with the world inserted at the markers; throws UserError if a marker is missing.
std::string ComposeModelXml(const std::string& robot_xml, const CourseWorld& world);

// compiles MJCF text; throws UserError with MuJoCo's message if it does not compile, or if the
// compiler emits a warning (the message is returned through `warning` when non-null instead).
// Compiles are serialized by a process-wide mutex (see mujoco_messages.h).
mjModel* LoadModelXml(const std::string& xml, std::string* warning = nullptr);

// writes the course's heightfield data into a compiled model (before any mjData or render context
// is made from it); throws UserError if an hfield is missing or its size differs.
void WriteHeightfields(mjModel* model, const CourseWorld& world);

}  // namespace sarnwalk::sim
