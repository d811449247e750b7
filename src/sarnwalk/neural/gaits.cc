#include "sarnwalk/neural/gaits.h"

#include "sarnwalk/common/error.h"

namespace sarnwalk::neural {

double GaitMi(std::string_view name) {
  for (const auto& g : kGaits) {
    if (g.name == name) return g.mi;
  }
  throw UserError("unknown gait '" + std::string(name) + "'; valid gaits: " + GaitNames());
}

std::string GaitNames() {
  std::string s;
  for (const auto& g : kGaits) s += (s.empty() ? "" : ", ") + std::string(g.name);
  return s;
}

}  // namespace sarnwalk::neural
