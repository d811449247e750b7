// The face escape (control/escape.h): the face and side neurons, the threshold, the clamp and the
// latched side, against values computed by hand.
#include "sarnwalk/control/escape.h"

#include <gtest/gtest.h>

#include <array>
#include <iterator>

namespace sarnwalk::control {
namespace {

// lp = 0.5, n_0 = 0.5, k_e = 2, a_max = 0.8, from n = s = 0:
//   {1, 0.2}: n = 0.5,     s = 0.4    -> a = 0 (at the threshold)
//   {1, 0.2}: n = 0.75,    s = 0.6    -> a = 0.5, the left side (the face nearer on the right)
//   {0, 1}:   n = 0.875,   s = -0.2   -> a = min(0.75, 0.8) = 0.75, still the left (latched)
//   {0, 0}:   n = 0.4375,  s = -0.1   -> a = 0, the side is released
//   {0.2, 1}: n = 0.71875, s = -0.45  -> a = 0.4375, now the right side
//   {1, 1}:   n = 0.859375 (a = 0.71875), then 0.9296875 (a = 0.859375 -> clamped to 0.8)
TEST(Escape, TurnsAwayFromAFaceThatStaysNear) {
  EscapeParams p;
  p.gain = 2.0;
  p.threshold = 0.5;
  p.lowpass = 0.5;
  p.max = 0.8;
  EscapeState s;
  struct Tick {
    std::array<double, 2> range;  // US_R, US_L
    double face, side;            // n, s after the tick
    double left, right;           // the rises of I3, I4
    int turn;
  };
  const Tick ticks[] = {
      {{1.0, 0.2}, 0.5, 0.4, 0.0, 0.0, 0},
      {{1.0, 0.2}, 0.75, 0.6, 0.5, 0.0, 1},
      {{0.0, 1.0}, 0.875, -0.2, 0.75, 0.0, 1},
      {{0.0, 0.0}, 0.4375, -0.1, 0.0, 0.0, 0},
      {{0.2, 1.0}, 0.71875, -0.45, 0.0, 0.4375, -1},
      {{1.0, 1.0}, 0.859375, -0.225, 0.0, 0.71875, -1},
      {{1.0, 1.0}, 0.9296875, -0.1125, 0.0, 0.8, -1},
  };
  for (size_t t = 0; t < std::size(ticks); ++t) {
    const Tick& k = ticks[t];
    const auto rise = StepEscape(p, k.range, s);
    EXPECT_DOUBLE_EQ(s.face, k.face) << "tick " << t;
    EXPECT_NEAR(s.side, k.side, 1e-15) << "tick " << t;
    EXPECT_DOUBLE_EQ(rise[0], k.left) << "tick " << t;
    EXPECT_DOUBLE_EQ(rise[1], k.right) << "tick " << t;
    EXPECT_EQ(s.turn, k.turn) << "tick " << t;
  }
}

// off (gain 0): never a rise, whatever the sensors read.
TEST(Escape, OffByDefault) {
  const EscapeParams p;
  EscapeState s;
  for (int t = 0; t < 1000; ++t) {
    const auto rise = StepEscape(p, {1.0, 1.0}, s);
    ASSERT_EQ(rise[0], 0.0);
    ASSERT_EQ(rise[1], 0.0);
  }
  EXPECT_GT(s.face, 0.99);
}

}  // namespace
}  // namespace sarnwalk::control
