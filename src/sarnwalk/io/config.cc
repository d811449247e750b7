#include "sarnwalk/io/config.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <toml++/toml.h>

namespace sarnwalk::io {
namespace {

void LoadNode(const toml::table& table, const std::string& prefix, std::string_view source,
              const std::vector<FieldRef>& fields) {
  for (const auto& [key, node] : table) {
    const std::string path = prefix + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      LoadNode(*sub, path + ".", source, fields);
      continue;
    }
    const FieldRef* field = nullptr;
    for (const auto& f : fields) {
      if (f.path == path) field = &f;
    }
    if (field == nullptr) {
      std::string valid;
      for (const auto& f : fields) valid += (valid.empty() ? "" : ", ") + f.path;
      throw UserError(std::string(source) + ": unknown key '" + path + "'; valid keys: " + valid);
    }
    std::string text;
    if (auto s = node.value<std::string>(); s && node.is_string()) {
      text = *s;
    } else if (node.is_boolean()) {
      text = *node.value<bool>() ? "true" : "false";
    } else if (node.is_integer()) {
      text = std::to_string(*node.value<std::int64_t>());
    } else if (node.is_floating_point()) {
      text = FormatExact(*node.value<double>());
    } else {
      throw UserError(std::string(source) + ": " + path + " must be a single value (" +
                      field->RangeText() + ")");
    }
    if (field->kind == FieldKind::kString && !node.is_string()) {
      throw UserError(std::string(source) + ": " + path + " must be a string (" +
                      field->RangeText() + ")");
    }
    try {
      field->SetFromText(text);
    } catch (const UserError& e) {
      throw UserError(std::string(source) + ": " + e.what());
    }
  }
}

// a TOML basic string: quoted, with quotes, backslashes and control characters escaped.
std::string TomlString(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace

void LoadToml(std::string_view text, std::string_view source, const std::vector<FieldRef>& fields) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
        << e.description();
    throw UserError(msg.str());
  }
  LoadNode(table, "", source, fields);
}

void LoadTomlFile(const std::filesystem::path& path, const std::vector<FieldRef>& fields) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw UserError("config file '" + path.string() + "' is not a regular file");
  }
  std::ifstream in(path);
  if (!in) throw UserError("cannot read config file '" + path.string() + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  LoadToml(buf.str(), path.string(), fields);
}

void ApplyAssignments(const std::vector<std::string>& assignments,
                      const std::vector<FieldRef>& fields) {
  for (const auto& a : assignments) ApplyAssignment(fields, a);
}

std::string ToToml(const std::vector<FieldRef>& fields) {
  // group by section (everything before the last dot), keeping first-seen order.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const FieldRef*>> groups;
  for (const auto& f : fields) {
    const size_t dot = f.path.rfind('.');
    const std::string section = dot == std::string::npos ? "" : f.path.substr(0, dot);
    if (!groups.count(section)) order.push_back(section);
    groups[section].push_back(&f);
  }
  std::ostringstream out;
  for (const auto& section : order) {
    if (!section.empty()) out << "\n[" << section << "]\n";
    for (const FieldRef* f : groups[section]) {
      const size_t dot = f->path.rfind('.');
      const std::string key = dot == std::string::npos ? f->path : f->path.substr(dot + 1);
      std::string value = f->ValueText();
      if (f->kind == FieldKind::kString) value = TomlString(value);
      if (f->kind == FieldKind::kDouble && value.find_first_of(".eEn") == std::string::npos) {
        value += ".0";
      }
      out << key << " = " << value;
      std::string comment = f->unit.empty() ? "" : f->unit;
      comment += (comment.empty() ? "" : "; ") + f->RangeText();
      if (!f->doc.empty()) comment += "; " + f->doc;
      out << "  # " << comment << "\n";
    }
  }
  return out.str();
}

nlohmann::json ToJson(const std::vector<FieldRef>& fields) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : fields) {
    switch (f.kind) {
      case FieldKind::kDouble: j[f.path] = *static_cast<double*>(f.ptr); break;
      case FieldKind::kInt: j[f.path] = *static_cast<int*>(f.ptr); break;
      case FieldKind::kUint64: j[f.path] = *static_cast<std::uint64_t*>(f.ptr); break;
      case FieldKind::kBool: j[f.path] = *static_cast<bool*>(f.ptr); break;
      case FieldKind::kString: j[f.path] = *static_cast<std::string*>(f.ptr); break;
      case FieldKind::kCount: break;
    }
  }
  return j;
}

}  // namespace sarnwalk::io
