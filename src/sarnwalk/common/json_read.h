#pragma once
// Reading saved JSON documents (forward-model files) with messages that name the file and the
// place. Each function takes `where`, "<file>: <path in the document>" (e.g. "m.json:
// legs.R0.sarn"), and throws UserError "<where>: <what was expected>, got <what was there>".
// Nothing here takes more memory than the parsed document already holds.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/common/params.h"

namespace sarnwalk {

// the deepest nesting of arrays and objects a saved document may have (a forward-model file has 6).
inline constexpr int kMaxJsonDepth = 32;

// parses `text`; throws UserError naming `source` for text that is not one JSON document or nests
// deeper than kMaxJsonDepth.
nlohmann::json ParseJson(std::string_view text, const std::string& source);

// "an object", "an array of 3", "a string", "null", ... (for messages).
std::string DescribeJson(const nlohmann::json& j);

// j must be an object holding exactly `keys` ("<where>: 'x' missing", "<where>: unknown key 'y'
// (valid: ...)").
void ExpectKeys(const nlohmann::json& j, const std::vector<std::string_view>& keys,
                const std::string& where);

// the member `key` of the object j ("<where>: 'key' missing").
const nlohmann::json& Member(const nlohmann::json& j, std::string_view key,
                             const std::string& where);

// a number (an integer reads as a double too).
double JsonNumber(const nlohmann::json& j, const std::string& where);
// an integer in [lo, hi] (not 3.0: a whole double is no integer here).
long long JsonInteger(const nlohmann::json& j, long long lo, long long hi,
                      const std::string& where);
bool JsonBool(const nlohmann::json& j, const std::string& where);
const std::string& JsonString(const nlohmann::json& j, const std::string& where);

// the fields of a parameter struct (common/params.h) as nested objects: the field at path
// "reservoir.units" is j["reservoir"]["units"]; doubles, integers, booleans and strings as such.
nlohmann::json FieldsToJson(const std::vector<FieldRef>& fields);

// sets every field from FieldsToJson's form, then checks each range; throws UserError for a
// missing, unknown, mistyped or out-of-range parameter ("<where>: reservoir.units must be in
// [1, 100000], got 0").
void FieldsFromJson(const nlohmann::json& j, const std::vector<FieldRef>& fields,
                    const std::string& where);

}  // namespace sarnwalk
