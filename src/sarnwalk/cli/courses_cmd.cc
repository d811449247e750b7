// `sarnwalk courses`: the test courses with their parameters, units, defaults and ranges.
#include <nlohmann/json.hpp>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/sim/course.h"

namespace sarnwalk::cli {
namespace {

std::string CoursesText() {
  std::string out;
  for (const auto& entry : sim::CourseRegistry()) {
    auto course = entry.make();
    out += std::string(course->name()) + ": " + std::string(course->doc()) + "\n";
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
    nlohmann::json params = nlohmann::json::array();
    for (const auto& f : course->Fields()) {
      nlohmann::json p;
      p["name"] = f.path;
      p["unit"] = f.unit;
      if (f.kind == FieldKind::kInt) {
        p["default"] = *static_cast<int*>(f.ptr);
      } else {
        p["default"] = *static_cast<double*>(f.ptr);
      }
      p["lo"] = f.lo;
      p["hi"] = f.hi;
      p["range"] = f.RangeText();
      p["doc"] = f.doc;
      params.push_back(p);
    }
    list.push_back({{"name", course->name()}, {"doc", course->doc()}, {"params", params}});
  }
  return list.dump(2) + "\n";
}

}  // namespace

void AddCoursesCommand(CLI::App& app, Context& ctx) {
  auto format = std::make_shared<std::string>("text");
  CLI::App* sub = app.add_subcommand(
      "courses", "list the test courses with their parameters (units, defaults, ranges)");
  sub->add_option("--format", *format, "output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  sub->callback([format, &ctx] {
    Emit(*format == "json" ? CoursesJson() : CoursesText(), "");
    ctx.exit_code = 0;
  });
}

}  // namespace sarnwalk::cli
