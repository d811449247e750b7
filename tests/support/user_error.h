#pragma once
// The message of the UserError that `f` throws, or "" if it throws none.
#include <functional>
#include <string>

#include "sarnwalk/common/error.h"

namespace sarnwalk::testing {

inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sarnwalk::testing
