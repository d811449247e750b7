// Fuzzes the command-line assignments of a trial: `--param name=value` (sim::MakeCourse with the
// course's parameters) and `--set section.key=value` (ApplyAssignment on the trial parameters),
// checked together as `run COURSE` checks them (experiment::ValidateTrial), then builds the course's
// world for the accepted parameters (what a trial does next; a hang here is a finding too).
//
// Input: the course name on the first line, then one assignment per line: "--set key=value" for
// --set, anything else for --param. Properties beyond "UserError or nothing": accepted course
// parameters, written back as name=value from their shown values, are accepted again and give the
// same values.
#include <string>
#include <vector>

#include "fuzz/fuzz_util.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/sim/course.h"

using namespace sarnwalk;

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string_view text = fuzz::Text(data, size);
  std::vector<std::string> lines;
  for (size_t pos = 0; pos <= text.size();) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    lines.emplace_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  const std::string course = lines[0];
  std::vector<std::string> sets, course_params;
  for (size_t i = 1; i < lines.size(); ++i) {
    constexpr std::string_view kSet = "--set ";
    if (lines[i].starts_with(kSet)) {
      sets.push_back(lines[i].substr(kSet.size()));
    } else {
      course_params.push_back(lines[i]);
    }
  }

  experiment::TrialParams params;
  std::unique_ptr<sim::Course> made;
  if (!fuzz::Accepts([&] {
        params = experiment::TrialDefaultsFor(course);
        io::ApplyAssignments(sets, Flatten(params));
        params.course_params = course_params;
        experiment::ValidateTrial(params);
        made = sim::MakeCourse(params.course, params.course_params);
      })) {
    return 0;
  }

  // the shown values (as in --show-config and --help) are accepted back and mean the same
  std::vector<std::string> shown;
  for (const FieldRef& f : made->Fields()) shown.push_back(f.path + "=" + f.ValueText());
  std::unique_ptr<sim::Course> again;
  try {
    again = sim::MakeCourse(params.course, shown);
  } catch (const UserError& e) {
    fuzz::Fail(std::string("the shown course parameters are refused: ") + e.what());
  }
  if (io::ToJson(made->Fields()) != io::ToJson(again->Fields())) {
    fuzz::Fail("the shown course parameters give other values: " + io::ToJson(made->Fields()).dump() +
               " vs " + io::ToJson(again->Fields()).dump());
  }

  fuzz::Accepts([&] { made->Build(params.seed); });
  return 0;
}
