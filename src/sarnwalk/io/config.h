#pragma once
// Config files (TOML, toml++) and overrides on the flat field list of common/params.h.
// Unknown keys are an error: a typo must never be silently ignored.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sarnwalk/common/params.h"

namespace sarnwalk::io {

// reads TOML text into the fields; throws UserError for a syntax error, an unknown key, a value of
// the wrong type or out of range. `source` names the text in messages (a file path).
void LoadToml(std::string_view text, std::string_view source, const std::vector<FieldRef>& fields);

// reads a TOML file; a missing or unreadable file is a UserError.
void LoadTomlFile(const std::filesystem::path& path, const std::vector<FieldRef>& fields);

// applies every "key=value" of --set, in order.
void ApplyAssignments(const std::vector<std::string>& assignments, const std::vector<FieldRef>& fields);

// the fields as TOML text (sections from the dotted paths), for run logs and `config show`.
std::string ToToml(const std::vector<FieldRef>& fields);

// the fields as a flat JSON object {"cpg.mi": 0.06, ...}.
nlohmann::json ToJson(const std::vector<FieldRef>& fields);

// loads the optional config file, then the --set overrides, then checks every range.
template <class T>
void Configure(T& params, const std::filesystem::path& file, const std::vector<std::string>& sets) {
  auto fields = Flatten(params);
  if (!file.empty()) LoadTomlFile(file, fields);
  ApplyAssignments(sets, fields);
  CheckFields(fields);
}

}  // namespace sarnwalk::io
