#include "sarnwalk/common/error.h"

#include <cstdio>

namespace sarnwalk {

std::string FormatNumber(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

}  // namespace sarnwalk
