#pragma once
// Delay lines between the premotor source neurons and the leg joints (Manoonpong et al. 2013;
// Dasgupta et al. 2015 section 2, element 4; the delays of the authors' AMOS II controller). Only
// the hind-leg source neurons exist (premotor.h); every other leg gets the source signal d steps
// earlier, x(t - d):
//
//   tau = 16, tau_L = 48 (steps)
//   TC  delay of right leg i (0 front, 1 middle, 2 hind): (2 - i) tau        (+ tau_L on the left)
//   CTr delay of right leg i:                              (2 - i)(tau + 1)  (+ tau_L on the left)
//   FTi delay: front/hind like TC; middle tau - 1                            (+ tau_L on the left)
//
//   joint  R0  R1  R2  L0  L1  L2
//   TC     32  16   0  80  64  48
//   CTr    34  17   0  82  65  48
//   FTi    32  15   0  80  63  48
//
// A line starts filled with zeros.
#include <array>
#include <vector>

#include "sarnwalk/common/amos2.h"

namespace sarnwalk::neural {

inline constexpr int kTau = 16;   // steps, ipsilateral delay unit
inline constexpr int kTauL = 48;  // steps, contralateral (left) delay
// delays per leg in the order R0, R1, R2, L0, L1, L2, steps.
inline constexpr std::array<int, kNumLegs> kTcDelay = {32, 16, 0, 80, 64, 48};
inline constexpr std::array<int, kNumLegs> kCtrDelay = {34, 17, 0, 82, 65, 48};
inline constexpr std::array<int, kNumLegs> kFtiDelay = {32, 15, 0, 80, 63, 48};
inline constexpr int kMaxDelay = 82;  // steps, longest delay of the tables

// a fixed-capacity ring buffer: Push(x(t)), then At(d) = x(t - d). No allocation after
// construction.
class DelayLine {
 public:
  explicit DelayLine(int max_delay = kMaxDelay)
      : buffer_(static_cast<size_t>(max_delay) + 1, 0.0) {}

  void Push(double x) {
    head_ = head_ + 1 == buffer_.size() ? 0 : head_ + 1;
    buffer_[head_] = x;
  }
  // the value pushed d steps ago (d = 0: the newest); zero before it was filled.
  double At(int d) const {
    const size_t n = buffer_.size();
    return buffer_[(head_ + n - static_cast<size_t>(d) % n) % n];
  }
  void Clear() {
    std::fill(buffer_.begin(), buffer_.end(), 0.0);
    head_ = 0;
  }
  int max_delay() const { return static_cast<int>(buffer_.size()) - 1; }

 private:
  std::vector<double> buffer_;
  size_t head_ = 0;
};

}  // namespace sarnwalk::neural
