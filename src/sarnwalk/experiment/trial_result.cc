#include "sarnwalk/experiment/trial_result.h"

#include <cmath>
#include <limits>
#include <type_traits>

#include "sarnwalk/common/error.h"

namespace sarnwalk::experiment {
namespace {

struct JsonWriter {
  nlohmann::json& out;
  template <class T>
  void operator()(std::string_view name, const T& value, const ResultSpec& /*spec*/) {
    if constexpr (std::is_same_v<T, double>) {
      out[std::string(name)] = std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
    } else {
      out[std::string(name)] = value;
    }
  }
};

struct JsonReader {
  const nlohmann::json& in;
  template <class T>
  void operator()(std::string_view name, T& value, const ResultSpec& /*spec*/) {
    const auto it = in.find(std::string(name));
    const bool found = it != in.end();
    if constexpr (std::is_same_v<T, double>) {
      value = found && it->is_number() ? it->template get<double>()
                                       : std::numeric_limits<double>::quiet_NaN();
    } else if constexpr (std::is_same_v<T, bool>) {
      if (found && it->is_boolean()) value = it->template get<bool>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (found && it->is_string()) value = it->template get<std::string>();
    } else {
      if (found && it->is_number_integer()) value = it->template get<T>();
    }
  }
};

struct TableColumns {
  std::vector<std::string> names;
  template <class T>
  void operator()(std::string_view name, const T& /*value*/, const ResultSpec& spec) {
    if (spec.table) names.emplace_back(name);
  }
};

struct TableCells {
  std::vector<std::string> cells;
  template <class T>
  void operator()(std::string_view /*name*/, const T& value, const ResultSpec& spec) {
    if (!spec.table) return;
    if constexpr (std::is_same_v<T, double>) {
      cells.push_back(std::isfinite(value) ? FormatNumber(value) : std::string());
    } else if constexpr (std::is_same_v<T, bool>) {
      cells.emplace_back(value ? "1" : "0");
    } else if constexpr (std::is_same_v<T, std::string>) {
      cells.push_back(value);
    } else {
      cells.push_back(std::to_string(value));
    }
  }
};

}  // namespace

nlohmann::json ResultJson(const TrialResult& result) {
  nlohmann::json j = nlohmann::json::object();
  JsonWriter writer{j};
  result.Visit(writer);
  return j;
}

TrialResult ResultFromJson(const nlohmann::json& json) {
  static const nlohmann::json kNone = nlohmann::json::object();
  TrialResult r;
  r.status = "error";
  JsonReader reader{json.is_object() ? json : kNone};
  r.Visit(reader);
  return r;
}

std::vector<std::string> ResultTableColumns() {
  TableColumns columns;
  TrialResult().Visit(columns);
  return columns.names;
}

std::vector<std::string> ResultTableCells(const TrialResult& result) {
  TableCells cells;
  result.Visit(cells);
  return cells.cells;
}

std::string FailureText(const TrialResult& result) {
  if (result.success) return "";
  if (!result.reason.empty()) return result.reason;
  return "timeout: goal not reached in " + FormatNumber(result.sim_time_s) + " s";
}

}  // namespace sarnwalk::experiment
