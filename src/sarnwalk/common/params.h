#pragma once
// A field list written once: one list per parameter struct, looked up by name (docs/style.md).
//
// Every parameter struct lists its fields once in a member template
//
//   template <class V> void Visit(V& v) {
//     v("mi", mi, {.unit = "", .lo = 0.0, .hi = 0.5, .doc = "modulatory input of the CPG"});
//   }
//
// and nested structs with v.Section("cpg", cpg). Flatten() turns that list into FieldRefs with
// dotted paths ("cpg.mi"); config loading (io/config.h), `--set key=value` overrides, validation
// messages and run-log headers all work on that one flat list.
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sarnwalk/common/error.h"

namespace sarnwalk {

// what a field accepts, in one place: unit, closed range (or open ends), documentation, names.
struct Spec {
  std::string_view unit;                                 // "m", "s", "" = dimensionless
  double lo = -std::numeric_limits<double>::infinity();  // lowest valid value
  double hi = std::numeric_limits<double>::infinity();   // highest valid value
  bool lo_open = false;                                  // true: value must be > lo
  bool hi_open = false;                                  // true: value must be < hi
  std::string_view doc;                                  // one line for --help and docs
  std::initializer_list<std::string_view> choices = {};  // valid names for string fields
};

enum class FieldKind { kDouble, kInt, kUint64, kBool, kString, kCount };

// one field of a parameter struct, addressed by its dotted path.
struct FieldRef {
  std::string path;  // "cpg.mi"
  FieldKind kind = FieldKind::kDouble;
  void* ptr = nullptr;  // points into the visited struct
  std::string unit;
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  std::string doc;
  std::vector<std::string> choices;  // for kString fields with a fixed set of names

  // "[0, 0.5]", "(0, 1]", ">= 0", "one of: a, b".
  std::string RangeText() const;
  // the current value as text ("0.06", "true", "wave"); a double reads back exactly.
  std::string ValueText() const;
  // parses text into the field; throws UserError naming the path and the valid range.
  void SetFromText(std::string_view text) const;
  // throws UserError if the current value is out of range.
  void Check() const;
};

// collects FieldRefs from a Visit() list.
class Flattener {
 public:
  explicit Flattener(std::string prefix = "") : prefix_(std::move(prefix)) {}

  void operator()(std::string_view name, double& f, const Spec& s) {
    Add(name, FieldKind::kDouble, &f, s);
  }
  void operator()(std::string_view name, int& f, const Spec& s) {
    Add(name, FieldKind::kInt, &f, s);
  }
  void operator()(std::string_view name, std::uint64_t& f, const Spec& s) {
    Add(name, FieldKind::kUint64, &f, s);
  }
  void operator()(std::string_view name, bool& f, const Spec& s) {
    Add(name, FieldKind::kBool, &f, s);
  }
  void operator()(std::string_view name, std::string& f, const Spec& s) {
    Add(name, FieldKind::kString, &f, s);
  }

  template <class T>
  void Section(std::string_view name, T& sub) {
    Flattener inner(prefix_ + std::string(name) + ".");
    sub.Visit(inner);
    for (auto& f : inner.fields_) fields_.push_back(std::move(f));
  }

  std::vector<FieldRef>& fields() { return fields_; }

 private:
  void Add(std::string_view name, FieldKind kind, void* ptr, const Spec& s);
  std::string prefix_;
  std::vector<FieldRef> fields_;
};

// the flat field list of a parameter struct (pointers into `params`).
template <class T>
std::vector<FieldRef> Flatten(T& params, std::string prefix = "") {
  Flattener f(std::move(prefix));
  params.Visit(f);
  return std::move(f.fields());
}

// throws UserError for the first field out of its range ("cpg.mi must be in [0, 0.5], got 0.9").
void CheckFields(const std::vector<FieldRef>& fields);

template <class T>
void Validate(T& params, std::string prefix = "") {
  CheckFields(Flatten(params, std::move(prefix)));
}

// finds a field by dotted path; throws UserError listing the valid paths if there is none.
const FieldRef& FindField(const std::vector<FieldRef>& fields, std::string_view path);

// applies "path=value"; throws UserError on an unknown path, a malformed value or a bad range.
void ApplyAssignment(const std::vector<FieldRef>& fields, std::string_view assignment);

// a table of path, value, unit, range and doc lines (for --help and run logs).
std::string DescribeFields(const std::vector<FieldRef>& fields);

}  // namespace sarnwalk
