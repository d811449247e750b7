#include "sarnwalk/io/config.h"

#include <gtest/gtest.h>

#include "support/user_error.h"

#include <filesystem>
#include <fstream>

#include "sarnwalk/io/files.h"
#include "sarnwalk/neural/locomotion_network.h"

namespace sarnwalk::io {
namespace {

struct Config {
  neural::LocomotionParams locomotion;
  template <class V>
  void Visit(V& v) {
    v.Section("locomotion", locomotion);
  }
};

using testing::ErrorOf;

TEST(Config, LoadsTomlIntoTheFields) {
  Config c;
  LoadToml("[locomotion]\nmi = 0.09\ndirection = \"left\"\npsn_input = 0\n", "t.toml", Flatten(c));
  EXPECT_EQ(c.locomotion.mi, 0.09);
  EXPECT_EQ(c.locomotion.direction, "left");
  EXPECT_EQ(c.locomotion.psn_input, 0);
}

TEST(Config, UnknownKeysWrongTypesAndRangesAreErrors) {
  Config c;
  EXPECT_NE(ErrorOf([&] { LoadToml("[locomotion]\nmii = 0.1\n", "t.toml", Flatten(c)); })
                .find("t.toml: unknown key 'locomotion.mii'; valid keys: locomotion.mi"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] { LoadToml("[locomotion]\nmi = 0.7\n", "t.toml", Flatten(c)); }),
            "t.toml: locomotion.mi must be in [0, 0.5], got 0.7");
  EXPECT_NE(ErrorOf([&] { LoadToml("[locomotion]\ndirection = 3\n", "t.toml", Flatten(c)); }), "");
  EXPECT_NE(ErrorOf([&] { LoadToml("[locomotion\nmi=1", "t.toml", Flatten(c)); }).find("t.toml:1"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] { LoadTomlFile("/nonexistent/x.toml", Flatten(c)); }),
            "cannot read config file '/nonexistent/x.toml'");
}

TEST(Config, ShippedConfigLoadsAndRoundTrips) {
  Config c;
  Configure(c, std::filesystem::path(SARNWALK_SOURCE_DIR) / "configs/controller.toml",
            {"locomotion.mi=0.16"});
  EXPECT_EQ(c.locomotion.mi, 0.16);
  // the TOML dump loads back to the same values
  Config d;
  LoadToml(ToToml(Flatten(c)), "dump", Flatten(d));
  EXPECT_EQ(ToJson(Flatten(c)), ToJson(Flatten(d)));
}

// found by fuzz/config_fuzz.cc: doubles were written and read with 10 significant digits, so the
// --show-config text of the defaults loaded back to other values (reflex.an_fti_gain 11/23 became
// 0.4782608696) and a config value was rounded before it was checked.
struct Exact {
  double third = 1.0 / 3.0;
  double below_one = 0.5;
  template <class V>
  void Visit(V& v) {
    v("third", third, {.lo = 0.0, .hi = 1.0});
    v("below_one", below_one, {.lo = 0.0, .hi = 1.0, .hi_open = true});
  }
};

TEST(Config, DoublesRoundTripExactly) {
  Exact e;
  Exact d;
  d.third = 0;
  LoadToml(ToToml(Flatten(e)), "shown", Flatten(d));
  EXPECT_EQ(d.third, 1.0 / 3.0);
  EXPECT_EQ(ToJson(Flatten(e)), ToJson(Flatten(d)));
  LoadToml("below_one = 0.99999999999\nthird = 0.12345678901234567\n", "t.toml", Flatten(d));
  EXPECT_EQ(d.below_one, 0.99999999999);
  EXPECT_EQ(d.third, 0.12345678901234567);
  // and --set, shown and set again
  ApplyAssignments({"third=0.1234567890123"}, Flatten(d));
  const auto fields = Flatten(d);
  const FieldRef& third = FindField(fields, "third");
  Exact f;
  ApplyAssignments({"third=" + third.ValueText()}, Flatten(f));
  EXPECT_EQ(f.third, 0.1234567890123);
}

// found by fuzz/config_fuzz.cc: string values were written between quotes unescaped, so a value
// with a quote (course = "\" = ") gave a --show-config text that is not TOML.
struct Text {
  std::string name;
  template <class V>
  void Visit(V& v) {
    v("name", name, {.doc = "any text"});
  }
};

TEST(Config, StringsWithQuotesAndControlCharactersRoundTrip) {
  Text c;
  LoadToml("name = \"a \\\" = \\\\ \\t\\u0001 \u00e9\"\n", "t.toml", Flatten(c));
  EXPECT_EQ(c.name, "a \" = \\ \t\x01 \u00e9");
  Text d;
  LoadToml(ToToml(Flatten(c)), "shown", Flatten(d));
  EXPECT_EQ(d.name, c.name);
}

TEST(Files, AtomicWriteLeavesNoTemporaryAndReadsBack) {
  const auto dir = std::filesystem::temp_directory_path() / "sarnwalk_files_test";
  std::filesystem::remove_all(dir);
  WriteFileAtomic(dir / "sub" / "a.txt", "hello");
  EXPECT_EQ(ReadFile(dir / "sub" / "a.txt"), "hello");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir / "sub")) ++entries;
  EXPECT_EQ(entries, 1);
  EXPECT_THROW(WriteFileAtomic("/proc/sarnwalk/x", "y"), UserError);
  std::filesystem::remove_all(dir);
}

TEST(Files, TableCsvAndJson) {
  Table t;
  t.columns = {"a", "b"};
  t.rows = {{1, 0.5}, {2, 1e-9}};
  EXPECT_EQ(t.ToCsv(), "a,b\n1,0.5\n2,1e-09\n");
  EXPECT_EQ(t.ToJson(), "{\"columns\":[\"a\",\"b\"],\"rows\":[[1.0,0.5],[2.0,1e-09]]}\n");
}

}  // namespace
}  // namespace sarnwalk::io
