#include "sarnwalk/common/params.h"

#include <gtest/gtest.h>

#include "support/user_error.h"

#include "sarnwalk/common/rng.h"

namespace sarnwalk {
namespace {

struct Inner {
  double width = 0.15;
  int count = 3;
  template <class V>
  void Visit(V& v) {
    v("width", width, {.unit = "m", .lo = 0.0, .hi = 0.4, .doc = "gap width"});
    v("count", count, {.lo = 1, .hi = 10, .doc = "how many"});
  }
};

struct Outer {
  Inner gap;
  bool enabled = true;
  std::string mode = "a";
  double rate = 0.5;
  template <class V>
  void Visit(V& v) {
    v.Section("gap", gap);
    v("enabled", enabled, {.doc = "switch"});
    v("mode", mode, {.doc = "mode", .choices = {"a", "b"}});
    v("rate", rate, {.lo = 0.0, .hi = 1.0, .lo_open = true, .doc = "rate"});
  }
};

using testing::ErrorOf;

TEST(Params, FlattenGivesDottedPathsInOrder) {
  Outer o;
  auto fields = Flatten(o);
  ASSERT_EQ(fields.size(), 5u);
  EXPECT_EQ(fields[0].path, "gap.width");
  EXPECT_EQ(fields[1].path, "gap.count");
  EXPECT_EQ(fields[2].path, "enabled");
  EXPECT_EQ(fields[0].RangeText(), "[0, 0.4] m");
  EXPECT_EQ(fields[4].RangeText(), "(0, 1]");
  EXPECT_EQ(fields[3].RangeText(), "one of: a, b");
}

TEST(Params, AssignmentsSetValuesAndCheckRanges) {
  Outer o;
  auto fields = Flatten(o);
  ApplyAssignment(fields, "gap.width=0.2");
  EXPECT_EQ(o.gap.width, 0.2);
  ApplyAssignment(fields, " enabled = false ");
  EXPECT_FALSE(o.enabled);
  ApplyAssignment(fields, "mode=b");
  EXPECT_EQ(o.mode, "b");
  EXPECT_EQ(ErrorOf([&] { ApplyAssignment(fields, "gap.width=0.9"); }),
            "gap.width must be in [0, 0.4] m, got 0.9");
  EXPECT_EQ(ErrorOf([&] { ApplyAssignment(fields, "rate=0"); }), "rate must be in (0, 1], got 0");
  EXPECT_EQ(ErrorOf([&] { ApplyAssignment(fields, "mode=c"); }), "mode must be one of: a, b, got c");
  EXPECT_EQ(ErrorOf([&] { ApplyAssignment(fields, "gap.count=2.5"); }),
            "gap.count expects an integer ([1, 10]), got '2.5'");
  EXPECT_EQ(ErrorOf([&] { ApplyAssignment(fields, "gap.widht=1"); }),
            "unknown parameter 'gap.widht'; valid: gap.width, gap.count, enabled, mode, rate");
  EXPECT_EQ(ErrorOf([&] { ApplyAssignment(fields, "rate"); }), "expected key=value, got 'rate'");
  EXPECT_NE(ErrorOf([&] { ApplyAssignment(fields, "rate=nan"); }), "");
}

TEST(Params, ValidateCatchesDirectWrites) {
  Outer o;
  o.gap.count = 0;
  EXPECT_EQ(ErrorOf([&] { Validate(o); }), "gap.count must be in [1, 10], got 0");
}

TEST(Rng, SameSeedSameSequenceAndSaneMoments) {
  Rng a(42), b(42), c(43);
  EXPECT_EQ(a.NextU64(), b.NextU64());
  EXPECT_NE(a.NextU64(), c.NextU64());
  Rng r(7);
  double s = 0, s2 = 0, u = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal();
    s += x;
    s2 += x * x;
    u += r.Uniform();
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
  EXPECT_NEAR(u / n, 0.5, 0.005);
}

}  // namespace
}  // namespace sarnwalk
