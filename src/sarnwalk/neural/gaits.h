#pragma once
// The gait table: gaits are selected by the CPG's modulatory input MI, not by changing the delays.
// Fixed inter-leg delays (delay_line.h) combine with the MI-dependent CPG period T, so the phase
// lag of a leg is (delay / T) mod 1 (Manoonpong et al. 2013; Dasgupta et al. 2015 section 2). The
// MI values are those the authors' controllers use; T is simulated from cpg.h
// (tests/neural/cpg_test.cc checks four of them).
//
//   name           MI     T (steps)  reading of the CTr phase lags
//   wave           0.02   106.6      metachronal R2 -> R1 -> R0 -> L2 -> L1 -> L0 (slow wave)
//   fast_wave      0.04    75.3      metachronal, faster (gait1 of the reservoir controller)
//   tetrapod       0.06    60.2      R2/L1, R1/L0, R0/L2 pairs (gait2)
//   caterpillar    0.09    47.4      left and right legs of a pair in phase, back to front (gait3)
//   fast_tetrapod  0.14    35.9      tetrapod, faster
//   tripod         0.16    32.9      {R2, R0, L1} in antiphase with {R1, L2, L0}
//   fast_tripod    0.18    30.4      tripod, faster and less exact
#include <array>
#include <string>
#include <string_view>

namespace sarnwalk::neural {

struct Gait {
  std::string_view name;
  double mi;  // modulatory input of the CPG
};

inline constexpr std::array<Gait, 7> kGaits = {{
    {"wave", 0.02},
    {"fast_wave", 0.04},
    {"tetrapod", 0.06},
    {"caterpillar", 0.09},
    {"fast_tetrapod", 0.14},
    {"tripod", 0.16},
    {"fast_tripod", 0.18},
}};

// the MI of a gait by name; throws UserError listing the valid names.
double GaitMi(std::string_view name);

// "wave, fast_wave, ..." for messages and --help.
std::string GaitNames();

}  // namespace sarnwalk::neural
