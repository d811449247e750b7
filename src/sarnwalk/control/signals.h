#pragma once
// Recorded signals: what a control tick computes, one column of the per-tick time series each.
// A source (a controller, the network's signals, a sensor frame) lists its signals once, in a
// table of Signal entries: name, unit, meaning, the paper's symbol and how the value is read. The
// column names, the dictionary of the columns and every tick's values all come from that one
// table (DescribeSignals, AppendSignals), so no column is named in two places.
//
// A signal is one column, or one column per entry of `index_names` (the legs, the motors), named
// <name>_<index name> ("delta_R0"), read with the index. Booleans are read as 0 or 1.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::control {

// one column of the dictionary (the strings other than `name` are the table's literals).
struct SignalInfo {
  std::string name;       // column name
  std::string_view unit;  // "" = none (normalized or a count)
  std::string_view meaning;
  std::string_view symbol;  // the paper's symbol, "" if it has none
};

// one signal of a source of type Source.
template <class Source>
struct Signal {
  std::string_view name;
  std::string_view unit;
  std::string_view meaning;
  std::string_view symbol;
  double (*read)(const Source& source, int index);
  std::span<const std::string_view> index_names = {};  // empty: one column, index 0
};

// one column per leg, R0 ... L2.
inline constexpr std::span<const std::string_view> kPerLeg = kLegNames;
// one column per motor, TR0 ... BJ.
inline constexpr std::span<const std::string_view> kPerMotor = kMotorNames;

// appends the columns of `table` to `out`.
template <class Source>
void DescribeSignals(std::span<const Signal<Source>> table, std::vector<SignalInfo>& out) {
  for (const Signal<Source>& s : table) {
    if (s.index_names.empty()) {
      out.push_back({std::string(s.name), s.unit, s.meaning, s.symbol});
      continue;
    }
    for (std::string_view index : s.index_names) {
      out.push_back({std::string(s.name) + "_" + std::string(index), s.unit, s.meaning, s.symbol});
    }
  }
}

// appends the current values of `table` read from `source` to `row`, in the order of
// DescribeSignals (allocates only if `row` has to grow).
template <class Source>
void AppendSignals(std::span<const Signal<Source>> table, const Source& source,
                   std::vector<double>& row) {
  for (const Signal<Source>& s : table) {
    if (s.index_names.empty()) {
      row.push_back(s.read(source, 0));
      continue;
    }
    for (int i = 0; i < static_cast<int>(s.index_names.size()); ++i) {
      row.push_back(s.read(source, i));
    }
  }
}

// the locomotion network's signals of its last tick (neural/locomotion_network.h
// LocomotionSignals): CPG, PCPG, PSN and VRN outputs and the premotor signals of every leg.
std::span<const Signal<neural::LocomotionSignals>> NetworkSignals();

}  // namespace sarnwalk::control
