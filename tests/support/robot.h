#pragma once
// The robot model text (models/amos2.xml of the source tree), read once per test process.
#include <string>

#include "sarnwalk/io/files.h"

namespace sarnwalk::testing {

inline const std::string& RobotXml() {
  static const std::string xml =
      io::ReadFile(std::string(SARNWALK_SOURCE_DIR) + "/models/amos2.xml");
  return xml;
}

}  // namespace sarnwalk::testing
