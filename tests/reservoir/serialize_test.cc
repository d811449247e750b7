#include "sarnwalk/reservoir/serialize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/json_text.h"
#include "support/user_error.h"

namespace sarnwalk::reservoir {
namespace {

Sarn TrainedSarn() {
  SarnParams p;
  p.reservoir.seed = 12;
  Sarn sarn(p);
  sarn.reservoir.mutable_a()(3) = 1.2345678901234567;
  sarn.reservoir.SetTau(4, 13.0 / 3.0);
  Eigen::Vector3d d;
  for (int t = 0; t < 300; ++t) {
    d << std::sin(0.1 * t), std::cos(0.2 * t), 0.1;
    sarn.Train(std::sin(0.05 * t), d);
  }
  return sarn;
}

std::string ErrorOf(const nlohmann::json& j) {
  return testing::ErrorOf([&] { SarnFromJson(j, "m.json: sarn"); });
}

TEST(SerializeTest, ExactRoundTripThroughText) {
  Sarn a = TrainedSarn();
  const std::string text = PrettyJson(SarnToJson(a));
  Sarn b = SarnFromJson(nlohmann::json::parse(text), "m.json");
  EXPECT_EQ(PrettyJson(SarnToJson(b)), text);
  EXPECT_EQ(a.reservoir.w_rec(), b.reservoir.w_rec());
  EXPECT_EQ(a.reservoir.w_in(), b.reservoir.w_in());
  EXPECT_EQ(a.reservoir.a(), b.reservoir.a());
  EXPECT_EQ(a.reservoir.tau(), b.reservoir.tau());
  EXPECT_EQ(a.reservoir.leak(), b.reservoir.leak());
  EXPECT_EQ(a.reservoir.x(), b.reservoir.x());
  EXPECT_EQ(a.readout.weights(), b.readout.weights());
  EXPECT_EQ(a.readout.p_matrix(), b.readout.p_matrix());
  EXPECT_EQ(a.readout.updates(), b.readout.updates());
  EXPECT_EQ(a.params.reservoir.seed, b.params.reservoir.seed);
  EXPECT_EQ(a.params.rls.forgetting, b.params.rls.forgetting);
  // continuing both gives bitwise equal results (a chunked run through a file)
  Eigen::Vector3d d(0.3, -0.1, 0.7);
  for (int t = 0; t < 50; ++t) {
    EXPECT_EQ(a.Train(0.01 * t, d), b.Train(0.01 * t, d));
  }
  EXPECT_EQ(a.Predict(0.2), b.Predict(0.2));
}

TEST(SerializeTest, LayoutNamesEveryPart) {
  const nlohmann::json j = SarnToJson(TrainedSarn());
  EXPECT_EQ(j["params"]["reservoir"]["units"], 30);
  EXPECT_EQ(j["params"]["outputs"], 3);
  EXPECT_EQ(j["reservoir"]["w_rec"].size(), 30u);
  EXPECT_EQ(j["reservoir"]["w_rec"][0].size(), 30u);
  EXPECT_EQ(j["reservoir"]["w_in"][0].size(), 1u);
  EXPECT_EQ(j["reservoir"]["tau"].size(), 30u);
  EXPECT_EQ(j["rls"]["w_out"][0].size(), 3u);
  EXPECT_EQ(j["rls"]["updates"], 300);
}

TEST(SerializeTest, MalformedOrMismatchedEntriesAreUserErrors) {
  const nlohmann::json good = SarnToJson(TrainedSarn());
  auto edited = [&](auto&& edit) {
    nlohmann::json j = good;
    edit(j);
    return ErrorOf(j);
  };
  EXPECT_EQ(ErrorOf(nlohmann::json::array()),
            "m.json: sarn: expected an object, got an array of 0");
  EXPECT_EQ(edited([](auto& j) { j.erase("rls"); }), "m.json: sarn: 'rls' missing");
  EXPECT_EQ(edited([](auto& j) { j["colour"] = 1; }),
            "m.json: sarn: unknown key 'colour' (valid: params, reservoir, rls)");
  EXPECT_EQ(edited([](auto& j) { j["params"]["reservoir"]["units"] = 31; }),
            "m.json: sarn.reservoir.w_in: expected 31 rows of 1 numbers, got an array of 30");
  EXPECT_EQ(edited([](auto& j) { j["params"]["reservoir"]["units"] = 0; }),
            "m.json: sarn.params: reservoir.units must be in [1, 100000], got 0");
  EXPECT_EQ(edited([](auto& j) { j["params"]["reservoir"]["colour"] = 1; }),
            "m.json: sarn.params: unknown parameter reservoir.colour");
  EXPECT_EQ(edited([](auto& j) { j["params"]["rls"].erase("delta"); }),
            "m.json: sarn.params: parameter rls.delta missing");
  EXPECT_EQ(edited([](auto& j) { j["reservoir"]["a"][3] = "zz"; }),
            "m.json: sarn.reservoir.a[3]: expected a number, got \"zz\"");
  EXPECT_EQ(edited([](auto& j) { j["reservoir"]["w_rec"][2][5] = nullptr; }),
            "m.json: sarn.reservoir.w_rec[2][5]: expected a number, got null");
  EXPECT_EQ(edited([](auto& j) { j["reservoir"]["w_rec"][4].erase(0); }),
            "m.json: sarn.reservoir.w_rec: expected 30 rows of 30 numbers, got an array of 29 in "
            "row 4");
  EXPECT_EQ(edited([](auto& j) { j["rls"]["updates"] = -1; }),
            "m.json: sarn.rls.updates: expected an integer in [0, 4611686018427387904], got -1");
  EXPECT_EQ(edited([](auto& j) { j["reservoir"]["a"][0] = -1.0; }),
            "m.json: sarn: reservoir gains a must be > 0");
  EXPECT_EQ(edited([](auto& j) { j["reservoir"]["tau"][0] = 1000.0; }),
            "m.json: sarn: reservoir tau must lie in [tau_min, tau_max] = [1, 50]");
  // a reservoir larger than the data is refused before its memory is taken (100000 x 100000
  // doubles would be 80 GB)
  EXPECT_EQ(edited([](auto& j) { j["params"]["reservoir"]["units"] = 100000; }),
            "m.json: sarn.reservoir.w_in: expected 100000 rows of 1 numbers, got an array of 30");
  EXPECT_EQ(
      edited([](auto& j) { j["params"]["outputs"] = 100000; }),
      "m.json: sarn.rls.w_out: expected 30 rows of 100000 numbers, got an array of 3 in row 0");
}

TEST(SerializeTest, SarnBundlesReservoirAndReadout) {
  SarnParams p;
  EXPECT_EQ(p.reservoir.units, 30);
  EXPECT_EQ(p.reservoir.inputs, 1);
  EXPECT_EQ(p.outputs, 3);
  Sarn sarn(p);
  EXPECT_EQ(sarn.readout.inputs(), 30);
  EXPECT_EQ(sarn.readout.outputs(), 3);
  EXPECT_EQ(sarn.Predict(0.5), Eigen::Vector3d::Zero());  // W^out(0) = 0
  p.outputs = 0;
  EXPECT_THROW(Sarn{p}, UserError);
}

}  // namespace
}  // namespace sarnwalk::reservoir
