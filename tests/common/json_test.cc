#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "sarnwalk/common/json_read.h"
#include "sarnwalk/common/json_text.h"
#include "support/user_error.h"

namespace sarnwalk {
namespace {

// the expected texts are Python 3's repr() of the same doubles.
TEST(JsonText, DoublesAreWrittenAsPythonsRepr) {
  const std::pair<double, const char*> cases[] = {
      {5e-324, "5e-324"},
      {2.2250738585072014e-308, "2.2250738585072014e-308"},
      {std::numeric_limits<double>::max(), "1.7976931348623157e+308"},
      {0.1, "0.1"},
      {1.0 / 3.0, "0.3333333333333333"},
      {1e16, "1e+16"},
      {1e15, "1000000000000000.0"},
      {1e-5, "1e-05"},
      {1e-4, "0.0001"},
      {0.00012345, "0.00012345"},
      {123456789.0, "123456789.0"},
      {-0.0, "-0.0"},
      {0.0, "0.0"},
      {1.5, "1.5"},
      {100.0, "100.0"},
      {9007199254740992.0, "9007199254740992.0"},
      {1152921504606846976.0, "1.152921504606847e+18"},
      {1e22, "1e+22"},
      {0.1 + 0.2, "0.30000000000000004"},
      {-1234.5e-10, "-1.2345e-07"},
  };
  for (const auto& [v, text] : cases) EXPECT_EQ(PythonFloatText(v), text);
  EXPECT_NE(testing::ErrorOf([] { PythonFloatText(std::nan("")); }).find("has no JSON form"),
            std::string::npos);
  EXPECT_THROW(PythonFloatText(-std::numeric_limits<double>::infinity()), UserError);
}

// every finite double reads back to the same bits (random bit patterns and decimal-looking values)
TEST(JsonText, DoublesReadBackBitForBit) {
  std::mt19937_64 rng(7);
  nlohmann::json values = nlohmann::json::array();
  std::vector<double> want;
  for (int i = 0; i < 20000; ++i) {
    double v = 0;
    if (i % 2 == 0) {
      const std::uint64_t bits = rng();
      std::memcpy(&v, &bits, sizeof v);
      if (!std::isfinite(v)) continue;
    } else {
      v = static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000) /
          std::pow(10.0, static_cast<double>(rng() % 12));
    }
    values.push_back(v);
    want.push_back(v);
  }
  for (const std::string& text : {CanonicalJson(values), PrettyJson(values)}) {
    const nlohmann::json back = nlohmann::json::parse(text);
    ASSERT_EQ(back.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
      const double got = back[i].get<double>();
      ASSERT_EQ(std::memcmp(&got, &want[i], sizeof got), 0) << PythonFloatText(want[i]);
    }
  }
}

// the canonical text is Python's json.dumps(j, sort_keys=True, separators=(",", ":"))
TEST(JsonText, CanonicalTextIsPythonsSortedCompactDump) {
  const nlohmann::json j = nlohmann::json::parse(
      R"({"b": [1, 2.5, null, true], "a": "x\"\\\n\u0001\u007f\u00e9\ud83d\ude00", "c": {},
          "d": [], "e": -3, "f": 18446744073709551615})");
  EXPECT_EQ(CanonicalJson(j),
            R"({"a":"x\"\\\n\u0001\u007f\u00e9\ud83d\ude00","b":[1,2.5,null,true],"c":{},"d":[],)"
            R"("e":-3,"f":18446744073709551615})");
}

TEST(JsonText, PrettyTextKeepsRowsOfNumbersOnOneLine) {
  const nlohmann::json j = {{"m", {{1.0, 2.0}, {3.0, 4.5}}}, {"v", {0.5, nullptr}}, {"k", "s"}};
  EXPECT_EQ(PrettyJson(j),
            "{\n"
            "  \"k\": \"s\",\n"
            "  \"m\": [\n"
            "    [1.0, 2.0],\n"
            "    [3.0, 4.5]\n"
            "  ],\n"
            "  \"v\": [0.5, null]\n"
            "}\n");
}

TEST(JsonRead, ParseErrorsNameTheSource) {
  EXPECT_EQ(ParseJson("[1, 2]", "f.json"), nlohmann::json::array({1, 2}));
  EXPECT_NE(testing::ErrorOf([] {
              ParseJson("{\"a\": ", "f.json");
            }).find("f.json: not a JSON document: parse error"),
            std::string::npos);
  EXPECT_NE(testing::ErrorOf([] { ParseJson("1e400", "f.json"); }).find("f.json: not a JSON"),
            std::string::npos);
  const std::string deep =
      std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']');
  EXPECT_NE(testing::ErrorOf([&] { ParseJson(deep, "f.json"); }).find("f.json: nested deeper than"),
            std::string::npos);
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(ParseJson(ok, "f.json"));
}

TEST(JsonRead, ValuesAreCheckedWithTheirPlace) {
  const nlohmann::json j = nlohmann::json::parse(R"({"a": 1, "b": 2.5, "c": "x", "d": true})");
  EXPECT_NO_THROW(ExpectKeys(j, {"a", "b", "c", "d"}, "f: o"));
  EXPECT_EQ(testing::ErrorOf([&] {
              ExpectKeys(j, {"a", "b", "c", "d", "e"}, "f: o");
            }),
            "f: o: 'e' missing");
  EXPECT_EQ(testing::ErrorOf([&] {
              ExpectKeys(j, {"a", "b", "c"}, "f: o");
            }),
            "f: o: unknown key 'd' (valid: a, b, c)");
  EXPECT_EQ(JsonNumber(j["a"], "f: a"), 1.0);
  EXPECT_EQ(JsonNumber(j["b"], "f: b"), 2.5);
  EXPECT_EQ(testing::ErrorOf([&] { JsonNumber(j["c"], "f: c"); }),
            "f: c: expected a number, got \"x\"");
  EXPECT_EQ(JsonInteger(j["a"], 0, 3, "f: a"), 1);
  EXPECT_EQ(testing::ErrorOf([&] { JsonInteger(j["b"], 0, 3, "f: b"); }),
            "f: b: expected an integer in [0, 3], got 2.5");
  EXPECT_EQ(testing::ErrorOf([&] { JsonInteger(j["a"], 2, 3, "f: a"); }),
            "f: a: expected an integer in [2, 3], got 1");
  EXPECT_EQ(testing::ErrorOf([&] { JsonBool(j["a"], "f: a"); }),
            "f: a: expected true or false, got 1");
  EXPECT_EQ(testing::ErrorOf([&] { Member(j, "z", "f"); }), "f: 'z' missing");
  EXPECT_EQ(JsonString(Member(j, "c", "f"), "f: c"), "x");
}

struct Inner {
  double width = 0.15;
  int count = 3;
  template <class V>
  void Visit(V& v) {
    v("width", width, {.unit = "m", .lo = 0.0, .hi = 0.4});
    v("count", count, {.lo = 1, .hi = 10});
  }
};

struct Outer {
  Inner gap;
  bool enabled = true;
  std::string mode = "a";
  std::uint64_t seed = 18446744073709551615ULL;
  template <class V>
  void Visit(V& v) {
    v.Section("gap", gap);
    v("enabled", enabled, {});
    v("mode", mode, {.choices = {"a", "b"}});
    v("seed", seed, {});
  }
};

TEST(JsonRead, FieldListsRoundTripAndRefuseBadEntries) {
  Outer a;
  a.gap.width = 0.1 + 0.2;
  a.gap.count = 7;
  a.enabled = false;
  a.mode = "b";
  const nlohmann::json j = FieldsToJson(Flatten(a));
  EXPECT_EQ(CanonicalJson(j),
            R"({"enabled":false,"gap":{"count":7,"width":0.30000000000000004},"mode":"b",)"
            R"("seed":18446744073709551615})");
  Outer b;
  FieldsFromJson(j, Flatten(b), "f: params");
  EXPECT_EQ(b.gap.width, a.gap.width);
  EXPECT_EQ(b.gap.count, 7);
  EXPECT_FALSE(b.enabled);
  EXPECT_EQ(b.mode, "b");
  EXPECT_EQ(b.seed, a.seed);
  auto error = [&](const std::string& edited) {
    Outer c;
    return testing::ErrorOf(
        [&] { FieldsFromJson(nlohmann::json::parse(edited), Flatten(c), "f: p"); });
  };
  EXPECT_EQ(error(R"({"enabled":false,"gap":{"count":7},"mode":"b","seed":1})"),
            "f: p: parameter gap.width missing");
  EXPECT_EQ(error(R"({"enabled":false,"gap":3,"mode":"b","seed":1})"),
            "f: p: parameter gap.width missing");
  EXPECT_EQ(error(R"({"enabled":false,"gap":{"count":7,"width":0.1,"x":1},"mode":"b","seed":1})"),
            "f: p: unknown parameter gap.x");
  EXPECT_EQ(error(R"({"enabled":false,"gap":{"count":7.0,"width":0.1},"mode":"b","seed":1})"),
            "f: p: gap.count: expected an integer in [-2147483648, 2147483647], got 7.0");
  EXPECT_EQ(error(R"({"enabled":false,"gap":{"count":7,"width":0.1},"mode":"b","seed":-1})"),
            "f: p: seed: expected an integer in [0, 2^64), got -1");
  EXPECT_EQ(error(R"({"enabled":false,"gap":{"count":70,"width":0.1},"mode":"b","seed":1})"),
            "f: p: gap.count must be in [1, 10], got 70");
  EXPECT_NE(error(R"({"enabled":false,"gap":{"count":7,"width":0.1},"mode":"c","seed":1})")
                .find("f: p: mode must be one of"),
            std::string::npos);
}

}  // namespace
}  // namespace sarnwalk
