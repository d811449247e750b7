#include "sarnwalk/common/params.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <sstream>

#include "sarnwalk/common/names.h"

namespace sarnwalk {
namespace {

std::string Trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t");
  size_t e = s.find_last_not_of(" \t");
  if (b == std::string_view::npos) return "";
  return std::string(s.substr(b, e - b + 1));
}

}  // namespace

void Flattener::Add(std::string_view name, FieldKind kind, void* ptr, const Spec& s) {
  FieldRef f;
  f.path = prefix_ + std::string(name);
  f.kind = kind;
  f.ptr = ptr;
  f.unit = std::string(s.unit);
  f.lo = s.lo;
  f.hi = s.hi;
  f.lo_open = s.lo_open;
  f.hi_open = s.hi_open;
  f.doc = std::string(s.doc);
  for (auto c : s.choices) f.choices.emplace_back(c);
  fields_.push_back(std::move(f));
}

std::string FieldRef::RangeText() const {
  if (kind == FieldKind::kBool) return "true or false";
  if (kind == FieldKind::kString) {
    return choices.empty() ? "any text" : "one of: " + JoinNames(choices);
  }
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string u = unit.empty() ? "" : " " + unit;
  if (has_lo && has_hi) {
    return std::string(lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
           (hi_open ? ")" : "]") + u;
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + FormatNumber(lo) + u;
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + FormatNumber(hi) + u;
  return "any number" + u;
}

std::string FieldRef::ValueText() const {
  switch (kind) {
    case FieldKind::kDouble: return FormatExact(*static_cast<double*>(ptr));
    case FieldKind::kInt: return std::to_string(*static_cast<int*>(ptr));
    case FieldKind::kUint64: return std::to_string(*static_cast<std::uint64_t*>(ptr));
    case FieldKind::kBool: return *static_cast<bool*>(ptr) ? "true" : "false";
    case FieldKind::kString: return *static_cast<std::string*>(ptr);
    case FieldKind::kCount: break;
  }
  return "";
}

void FieldRef::Check() const {
  auto fail = [&](const std::string& got) {
    throw UserError(path + " must be " +
                    (kind == FieldKind::kString ? RangeText() : "in " + RangeText()) + ", got " + got);
  };
  double v = 0;
  switch (kind) {
    case FieldKind::kDouble: v = *static_cast<double*>(ptr); break;
    case FieldKind::kInt: v = *static_cast<int*>(ptr); break;
    case FieldKind::kUint64: v = static_cast<double>(*static_cast<std::uint64_t*>(ptr)); break;
    case FieldKind::kBool: return;
    case FieldKind::kString: {
      const auto& s = *static_cast<std::string*>(ptr);
      if (!choices.empty() && std::find(choices.begin(), choices.end(), s) == choices.end()) fail(s);
      return;
    }
    case FieldKind::kCount: return;
  }
  if (std::isnan(v)) fail("nan");
  const bool below = lo_open ? !(v > lo) : v < lo;
  const bool above = hi_open ? !(v < hi) : v > hi;
  if (below || above) fail(ValueText());
}

void FieldRef::SetFromText(std::string_view raw) const {
  const std::string text = Trim(raw);
  auto bad = [&](const char* what) {
    throw UserError(path + " expects " + what + " (" + RangeText() + "), got '" + text + "'");
  };
  switch (kind) {
    case FieldKind::kDouble: {
      char* end = nullptr;
      double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') bad("a number");
      *static_cast<double*>(ptr) = v;
      break;
    }
    case FieldKind::kInt: {
      int v = 0;
      auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (text.empty() || ec != std::errc() || p != text.data() + text.size()) bad("an integer");
      *static_cast<int*>(ptr) = v;
      break;
    }
    case FieldKind::kUint64: {
      std::uint64_t v = 0;
      auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (text.empty() || ec != std::errc() || p != text.data() + text.size()) {
        bad("a non-negative integer");
      }
      *static_cast<std::uint64_t*>(ptr) = v;
      break;
    }
    case FieldKind::kBool:
      if (text == "true" || text == "1") {
        *static_cast<bool*>(ptr) = true;
      } else if (text == "false" || text == "0") {
        *static_cast<bool*>(ptr) = false;
      } else {
        bad("true or false");
      }
      break;
    case FieldKind::kString: *static_cast<std::string*>(ptr) = text; break;
    case FieldKind::kCount: break;
  }
  Check();
}

void CheckFields(const std::vector<FieldRef>& fields) {
  for (const auto& f : fields) f.Check();
}

const FieldRef& FindField(const std::vector<FieldRef>& fields, std::string_view path) {
  for (const auto& f : fields) {
    if (f.path == path) return f;
  }
  std::vector<std::string> names;
  for (const auto& f : fields) names.push_back(f.path);
  throw UserError("unknown parameter '" + std::string(path) + "'; valid: " + JoinNames(names));
}

void ApplyAssignment(const std::vector<FieldRef>& fields, std::string_view assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    throw UserError("expected key=value, got '" + std::string(assignment) + "'");
  }
  const std::string key = Trim(assignment.substr(0, eq));
  FindField(fields, key).SetFromText(assignment.substr(eq + 1));
}

std::string DescribeFields(const std::vector<FieldRef>& fields) {
  size_t width = 0;
  for (const auto& f : fields) width = std::max(width, f.path.size());
  std::ostringstream out;
  for (const auto& f : fields) {
    std::string value = f.ValueText();
    if (!f.unit.empty() && f.kind != FieldKind::kString && f.kind != FieldKind::kBool) {
      value += " " + f.unit;
    }
    out << "  " << f.path << std::string(width + 2 - f.path.size(), ' ') << value;
    out << std::string(value.size() < 14 ? 14 - value.size() : 1, ' ') << f.RangeText();
    if (!f.doc.empty()) out << "  " << f.doc;
    out << "\n";
  }
  return out.str();
}

}  // namespace sarnwalk
