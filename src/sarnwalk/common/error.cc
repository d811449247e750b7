#include "sarnwalk/common/error.h"

#include <charconv>
#include <cstdio>

namespace sarnwalk {

std::string FormatNumber(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

std::string ExactNumber(double value) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, value).ptr);
}

}  // namespace sarnwalk
