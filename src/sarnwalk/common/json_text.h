#pragma once
// JSON text of saved files (forward-model files) in the layout of Python's json module, so that a
// Python user recomputes a checksum over it with the standard library alone:
//
//   CanonicalJson(j) == json.dumps(j, sort_keys=True, separators=(",", ":"))
//
// for every j that nlohmann::json::parse returns (keys sorted bytewise, which for UTF-8 is Python's
// code-point order; strings escaped as with ensure_ascii=True).
//
// A double is written as Python's repr(float): the shortest digits d1 d2 ... dn that read back to
// the same double (std::to_chars), value = d1.d2...dn x 10^e, in fixed notation when -4 <= e <= 15
// ("0.0001", "1500.0", "-0.0"; a whole number ends in ".0") and else as "d1.d2...dne+XX" with a
// signed exponent of at least two digits ("1e-05", "1.5e+16"). So a double reads back to the same
// bits through nlohmann::json::parse and Python's json.load. A NaN or an infinity has no JSON form
// and is refused (UserError); files that keep "no value" write null themselves.
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace sarnwalk {

// compact: no whitespace (the checksummed form).
std::string CanonicalJson(const nlohmann::json& j);

// for files: objects one key per line (two-space indent, "key": value), arrays of numbers on one
// line ("[1.0, 2.5]"), arrays of arrays or objects one element per line; ends in a newline.
std::string PrettyJson(const nlohmann::json& j);

// one double as Python's repr(float) (above); throws UserError for NaN and infinities.
std::string PythonFloatText(double v);

}  // namespace sarnwalk
