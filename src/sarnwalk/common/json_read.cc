#include "sarnwalk/common/json_read.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/json_text.h"

namespace sarnwalk {
namespace {

// what a value is, with its text if short (for "got ..." in messages).
std::string Got(const nlohmann::json& j) {
  if (j.is_number() || j.is_boolean()) return CanonicalJson(j);
  if (j.is_string() && j.get_ref<const std::string&>().size() <= 40) return CanonicalJson(j);
  return DescribeJson(j);
}

[[noreturn]] void Expected(const std::string& where, const std::string& what,
                           const nlohmann::json& got) {
  throw UserError(where + ": expected " + what + ", got " + Got(got));
}

nlohmann::json::json_pointer Pointer(const std::string& dotted_path) {
  std::string p = "/" + dotted_path;
  std::replace(p.begin(), p.end(), '.', '/');
  return nlohmann::json::json_pointer(p);
}

// sets one field from its JSON value.
void SetField(const FieldRef& f, const nlohmann::json& v, const std::string& where) {
  const std::string at = where + ": " + f.path;
  switch (f.kind) {
    case FieldKind::kDouble:
      *static_cast<double*>(f.ptr) = JsonNumber(v, at);
      break;
    case FieldKind::kInt:
      *static_cast<int*>(f.ptr) = static_cast<int>(
          JsonInteger(v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), at));
      break;
    case FieldKind::kUint64:
      if (!v.is_number_unsigned()) Expected(at, "an integer in [0, 2^64)", v);
      *static_cast<std::uint64_t*>(f.ptr) = v.get<std::uint64_t>();
      break;
    case FieldKind::kBool:
      *static_cast<bool*>(f.ptr) = JsonBool(v, at);
      break;
    case FieldKind::kString:
      *static_cast<std::string*>(f.ptr) = JsonString(v, at);
      break;
    case FieldKind::kCount:
      break;
  }
}

}  // namespace

nlohmann::json ParseJson(std::string_view text, const std::string& source) {
  const nlohmann::json::parser_callback_t limit_depth =
      [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth >= kMaxJsonDepth) {  // depth counts from 0 at the outermost value
          throw UserError(source + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                          " levels: not a saved sarnwalk document");
        }
        return true;
      };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), limit_depth);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();  // "[json.exception.parse_error.101] parse error at ..."
    if (const size_t end = what.find("] ");
        what.starts_with("[json.") && end != std::string::npos) {
      what = what.substr(end + 2);
    }
    throw UserError(source + ": not a JSON document: " + what);
  }
}

std::string DescribeJson(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array of " + std::to_string(j.size());
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_float:
      return "a number";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return "an integer";
    default:
      return "null";
  }
}

void ExpectKeys(const nlohmann::json& j, const std::vector<std::string_view>& keys,
                const std::string& where) {
  if (!j.is_object()) Expected(where, "an object", j);
  std::string valid;
  for (std::string_view k : keys) {
    if (!j.contains(k)) throw UserError(where + ": '" + std::string(k) + "' missing");
    valid += (valid.empty() ? "" : ", ") + std::string(k);
  }
  for (const auto& item : j.items()) {
    if (std::find(keys.begin(), keys.end(), item.key()) == keys.end()) {
      throw UserError(where + ": unknown key '" + item.key() + "' (valid: " + valid + ")");
    }
  }
}

const nlohmann::json& Member(const nlohmann::json& j, std::string_view key,
                             const std::string& where) {
  if (!j.is_object()) Expected(where, "an object", j);
  const auto it = j.find(key);
  if (it == j.end()) throw UserError(where + ": '" + std::string(key) + "' missing");
  return *it;
}

double JsonNumber(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number()) Expected(where, "a number", j);
  const double v = j.get<double>();
  if (!std::isfinite(v)) Expected(where, "a finite number", j);
  return v;
}

long long JsonInteger(const nlohmann::json& j, long long lo, long long hi,
                      const std::string& where) {
  long long v = 0;
  bool ok = false;
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    ok = u <= static_cast<std::uint64_t>(std::numeric_limits<long long>::max());
    if (ok) v = static_cast<long long>(u);
  } else if (j.is_number_integer()) {
    v = j.get<std::int64_t>();
    ok = true;
  }
  if (!ok || v < lo || v > hi) {
    Expected(where, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", j);
  }
  return v;
}

bool JsonBool(const nlohmann::json& j, const std::string& where) {
  if (!j.is_boolean()) Expected(where, "true or false", j);
  return j.get<bool>();
}

const std::string& JsonString(const nlohmann::json& j, const std::string& where) {
  if (!j.is_string()) Expected(where, "a string", j);
  return j.get_ref<const std::string&>();
}

nlohmann::json FieldsToJson(const std::vector<FieldRef>& fields) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : fields) {
    nlohmann::json& v = j[Pointer(f.path)];
    switch (f.kind) {
      case FieldKind::kDouble:
        v = *static_cast<const double*>(f.ptr);
        break;
      case FieldKind::kInt:
        v = *static_cast<const int*>(f.ptr);
        break;
      case FieldKind::kUint64:
        v = *static_cast<const std::uint64_t*>(f.ptr);
        break;
      case FieldKind::kBool:
        v = *static_cast<const bool*>(f.ptr);
        break;
      case FieldKind::kString:
        v = *static_cast<const std::string*>(f.ptr);
        break;
      case FieldKind::kCount:
        break;
    }
  }
  return j;
}

void FieldsFromJson(const nlohmann::json& j, const std::vector<FieldRef>& fields,
                    const std::string& where) {
  if (!j.is_object()) Expected(where, "an object of parameters", j);
  std::set<std::string> known;
  for (const auto& f : fields) {
    const auto ptr = Pointer(f.path);
    const nlohmann::json* v = nullptr;
    try {
      if (j.contains(ptr)) v = &j.at(ptr);
    } catch (const nlohmann::json::exception&) {  // a number where a section should be
    }
    if (v == nullptr) throw UserError(where + ": parameter " + f.path + " missing");
    SetField(f, *v, where);
    known.insert(ptr.to_string());
  }
  const nlohmann::json flat = j.flatten();  // {"/gap/width": 0.15, ...}
  for (const auto& item : flat.items()) {
    if (!known.count(item.key())) {
      std::string path = item.key().substr(1);
      std::replace(path.begin(), path.end(), '/', '.');
      throw UserError(where + ": unknown parameter " + path);
    }
  }
  try {
    CheckFields(fields);
  } catch (const UserError& e) {
    throw UserError(where + ": " + e.what());
  }
}

}  // namespace sarnwalk
