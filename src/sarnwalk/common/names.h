#pragma once
// Names of the entries of a registry or of an enum's name table: one way to list them in a message
// and one way to look one up, so every "unknown X 'y'; valid: a, b, c" reads the same.
//
// An entry is either a string (std::string, std::string_view, const char*) or a struct with a
// `name` member (the registries' entry structs).
#include <string>
#include <string_view>
#include <type_traits>

#include "sarnwalk/common/error.h"

namespace sarnwalk {

template <class Entry>
std::string_view NameOf(const Entry& entry) {
  if constexpr (std::is_convertible_v<const Entry&, std::string_view>) {
    return entry;
  } else {
    return entry.name;
  }
}

// "a, b, c": the names of `entries` in their order.
template <class Range>
std::string JoinNames(const Range& entries) {
  std::string out;
  for (const auto& e : entries) {
    if (!out.empty()) out += ", ";
    out += NameOf(e);
  }
  return out;
}

// the position of the entry called `name`; throws UserError "unknown <what> '<name>'; valid: ..."
// if there is none.
template <class Range>
int IndexOfName(const Range& entries, std::string_view name, std::string_view what) {
  int i = 0;
  for (const auto& e : entries) {
    if (NameOf(e) == name) return i;
    ++i;
  }
  throw UserError("unknown " + std::string(what) + " '" + std::string(name) +
                  "'; valid: " + JoinNames(entries));
}

// the entry called `name` (a reference into `entries`); throws UserError as IndexOfName.
template <class Range>
const auto& FindByName(const Range& entries, std::string_view name, std::string_view what) {
  return *(std::begin(entries) + IndexOfName(entries, name, what));
}

}  // namespace sarnwalk
