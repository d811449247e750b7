#include "sarnwalk/neural/gaits.h"

#include "sarnwalk/common/names.h"

namespace sarnwalk::neural {

double GaitMi(std::string_view name) { return FindByName(kGaits, name, "gait").mi; }

std::string GaitNames() { return JoinNames(kGaits); }

}  // namespace sarnwalk::neural
