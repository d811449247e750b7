// `sarnwalk courses`: the test courses with their parameters, units, defaults and ranges, and what
// a trial on each takes unless told otherwise (gait, backbone mode, trial-parameter defaults).
#include <nlohmann/json.hpp>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::cli {
namespace {

// "gait wave, backbone climb" and the `sets`, if any.
std::string TrialDefaultsText(const sim::CourseDefaults& d) {
  std::string out =
      "  trial defaults: gait " + std::string(d.gait) + ", backbone " + std::string(d.backbone);
  for (std::string_view set : d.sets) out += ", " + std::string(set);
  return out + "\n";
}

std::string CoursesText() {
  std::string out;
  for (const auto& entry : sim::CourseRegistry()) {
    auto course = entry.make();
    out += std::string(course->name()) + ": " + std::string(course->doc()) + "\n";
    out += TrialDefaultsText(entry.defaults);
    out += DescribeFields(course->Fields());
    out += "\n";
  }
  out += "set a parameter with: sarnwalk run COURSE --param name=value\n";
  return out;
}

std::string CoursesJson() {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& entry : sim::CourseRegistry()) {
    auto course = entry.make();
    const auto fields = course->Fields();
    const nlohmann::json values = io::ToJson(fields);
    nlohmann::json params = nlohmann::json::array();
    for (const auto& f : fields) {
      nlohmann::json p;
      p["name"] = f.path;
      p["unit"] = f.unit;
      p["default"] = values[f.path];
      p["lo"] = f.lo;
      p["hi"] = f.hi;
      p["range"] = f.RangeText();
      p["doc"] = f.doc;
      params.push_back(p);
    }
    const sim::CourseDefaults& d = entry.defaults;
    const nlohmann::json trial_defaults = {
        {"gait", d.gait}, {"backbone", d.backbone}, {"sets", d.sets}};
    list.push_back({{"name", course->name()},
                    {"doc", course->doc()},
                    {"params", params},
                    {"trial_defaults", trial_defaults}});
  }
  return list.dump(2) + "\n";
}

}  // namespace

void AddCoursesCommand(CLI::App& app, Context& ctx) {
  auto format = std::make_shared<std::string>("text");
  CLI::App* sub = app.add_subcommand(
      "courses",
      "list the test courses with their parameters (units, defaults, ranges) and the gait, "
      "backbone mode and trial-parameter defaults a trial on each takes");
  sub->add_option("--format", *format, "output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  sub->callback([format, &ctx] {
    Emit(*format == "json" ? CoursesJson() : CoursesText(), "");
    ctx.exit_code = 0;
  });
}

}  // namespace sarnwalk::cli
