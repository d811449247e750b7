#include "sarnwalk/forward_model/model_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/json_text.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/forward_model/registry.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"
#include "support/user_error.h"

namespace sarnwalk::forward_model {
namespace {

// six small models, each trained a little on a square wave (gaits 0 and 1 stored, 2 not).
LegModels Trained(bool sarn) {
  LegModels models;
  for (int l = 0; l < kNumLegs; ++l) {
    if (sarn) {
      SarnModelParams p;
      p.sarn.reservoir.units = 8;
      p.pretrain.ip = p.pretrain.timescale = false;
      models[l] = std::make_unique<SarnForwardModel>(p, 10 + l);
    } else {
      AdaptiveNeuronParams p;
      p.output_gain = 40.0;  // not the default: the file keeps it
      models[l] = std::make_unique<AdaptiveNeuronModel>(p);
    }
    for (int g = 0; g < 2; ++g) {
      models[l]->SelectGait(g);
      for (int t = 0; t < 300; ++t) {
        const bool swing = (t + 7 * l) % (40 + 10 * g) < 6;
        models[l]->Train(swing ? 0.8 : -1.0, swing ? 0.0 : 1.0);
      }
      models[l]->StoreGait();
    }
    models[l]->ResetState();
  }
  return models;
}

void ExpectSamePredictions(LegModels& a, LegModels& b) {
  for (int l = 0; l < kNumLegs; ++l) {
    for (int g = 0; g < kNumGaitSlots; ++g) {
      a[l]->SelectGait(g);
      b[l]->SelectGait(g);
      a[l]->ResetState();
      b[l]->ResetState();
      for (int t = 0; t < 100; ++t) {
        const double u = t % 30 < 5 ? 0.9 : -1.0;
        ASSERT_EQ(a[l]->Predict(u), b[l]->Predict(u)) << "leg " << l << " gait " << g;
      }
    }
  }
}

TEST(ModelFile, SarnRoundTripIsExact) {
  LegModels models = Trained(true);
  const std::string text = SerializeLegModels(models);
  LegModels loaded = DeserializeLegModels(text, "t.json");
  EXPECT_EQ(SerializeLegModels(loaded), text);
  const auto& a = dynamic_cast<const SarnForwardModel&>(*models[4]);
  const auto& b = dynamic_cast<const SarnForwardModel&>(*loaded[4]);
  EXPECT_EQ(a.sarn().readout.p_matrix(), b.sarn().readout.p_matrix());
  EXPECT_EQ(a.sarn().reservoir.w_rec(), b.sarn().reservoir.w_rec());
  EXPECT_EQ(a.stored_weights().leftCols(2), b.stored_weights().leftCols(2));
  // gait 2 was never stored: NaN in memory, null in the file, NaN again after loading
  EXPECT_TRUE(std::isnan(b.stored_weights()(0, 2)));
  EXPECT_TRUE(nlohmann::json::parse(text)["legs"]["L0"]["stored"][2].is_null());
  ExpectSamePredictions(models, loaded);
}

TEST(ModelFile, AdaptiveNeuronRoundTripIsExact) {
  LegModels models = Trained(false);
  const std::string text = SerializeLegModels(models);
  LegModels loaded = DeserializeLegModels(text);
  EXPECT_EQ(SerializeLegModels(loaded), text);
  EXPECT_EQ(dynamic_cast<const AdaptiveNeuronModel&>(*loaded[0]).params().output_gain, 40.0);
  ExpectSamePredictions(models, loaded);
}

TEST(ModelFile, IsOneJsonDocumentWithFormatVersionKindAndLegs) {
  const nlohmann::json doc = nlohmann::json::parse(SerializeLegModels(Trained(false)));
  EXPECT_EQ(doc["format"], "sarnwalk-forward-models");
  EXPECT_EQ(doc["version"], 2);
  EXPECT_EQ(doc["kind"], "adaptive-neuron");
  EXPECT_EQ(doc["legs"].size(), 6u);
  EXPECT_EQ(doc["legs"]["R2"]["slots"].size(), 3u);
  EXPECT_EQ(doc["checksum"], ModelFileChecksum(doc));
  EXPECT_EQ(doc["checksum"].get<std::string>().rfind("fnv1a64:", 0), 0u);
}

std::string ErrorOf(std::string_view text) {
  return testing::ErrorOf([&] { DeserializeLegModels(text, "m.json"); });
}

// the document after `edit`, with its checksum recomputed.
template <class Edit>
std::string Resealed(const std::string& text, Edit&& edit) {
  nlohmann::json doc = nlohmann::json::parse(text);
  edit(doc);
  doc["checksum"] = ModelFileChecksum(doc);
  return PrettyJson(doc);
}

TEST(ModelFile, CorruptTruncatedAndForeignFilesAreClearErrors) {
  const std::string text = SerializeLegModels(Trained(false));
  std::string flipped = text;
  flipped[text.find('.', text.find("\"w_in\": ")) + 1] ^= 1;  // a digit of a weight
  EXPECT_EQ(
      ErrorOf(flipped).rfind("m.json: checksum mismatch: the file is corrupt (it says fnv1a64:", 0),
      0u)
      << ErrorOf(flipped);
  EXPECT_NE(ErrorOf(text.substr(0, text.size() / 2)).find("m.json: not a JSON document: "),
            std::string::npos);
  EXPECT_NE(ErrorOf("").find("m.json: not a JSON document"), std::string::npos);
  EXPECT_EQ(ErrorOf("[1]"),
            "m.json: not a sarnwalk forward-model file (expected a JSON object with "
            "\"format\": \"sarnwalk-forward-models\")");
  EXPECT_EQ(ErrorOf(Resealed(text, [](auto& d) { d["version"] = 3; })),
            "m.json: format version 3 is not supported (this build reads version 2)");
  EXPECT_EQ(ErrorOf(Resealed(text, [](auto& d) { d["version"] = "2"; })),
            "m.json: version: expected an integer in [0, 1073741824], got \"2\"");
  EXPECT_EQ(ErrorOf(Resealed(text, [](auto& d) { d["colour"] = "red"; })),
            "m.json: unknown key 'colour' (valid: checksum, format, kind, legs, version)");
  nlohmann::json no_checksum = nlohmann::json::parse(text);
  no_checksum.erase("checksum");
  EXPECT_EQ(ErrorOf(no_checksum.dump()), "m.json: 'checksum' missing");
}

TEST(ModelFile, UnknownKindsMissingLegsAndMalformedModelsAreRefused) {
  const std::string an = SerializeLegModels(Trained(false));
  const std::string sarn = SerializeLegModels(Trained(true));
  EXPECT_EQ(ErrorOf(Resealed(an, [](auto& d) { d["kind"] = "lstm"; })),
            "m.json: unknown forward model 'lstm'; valid: sarn, adaptive-neuron");
  EXPECT_EQ(ErrorOf(Resealed(an, [](auto& d) { d["legs"].erase("R1"); })),
            "m.json: legs: 'R1' missing");
  EXPECT_EQ(ErrorOf(Resealed(an, [](auto& d) { d["legs"]["R6"] = d["legs"]["R0"]; })),
            "m.json: legs: unknown key 'R6' (valid: R0, R1, R2, L0, L1, L2)");
  EXPECT_EQ(ErrorOf(Resealed(an, [](auto& d) { d["kind"] = "sarn"; })),
            "m.json: legs.R0: 'sarn' missing");
  EXPECT_EQ(ErrorOf(Resealed(an, [](auto& d) { d["legs"]["R0"]["slots"][0]["w_in"] = nullptr; })),
            "m.json: legs.R0.slots[0].w_in: expected a number, got null");
  EXPECT_EQ(ErrorOf(Resealed(an, [](auto& d) { d["legs"]["L1"]["slots"].erase(2); })),
            "m.json: legs.L1.slots: expected 3 gait slots, got an array of 2");
  EXPECT_EQ(ErrorOf(Resealed(an, [](auto& d) { d["legs"]["L1"]["params"]["output_gain"] = 0; })),
            "m.json: legs.L1.params: output_gain must be in (0, 1000], got 0");
  EXPECT_EQ(ErrorOf(Resealed(sarn, [](auto& d) { d["legs"]["R0"]["stored"][0].erase(3); })),
            "m.json: legs.R0.stored[0]: expected 8 numbers, got an array of 7");
  EXPECT_EQ(ErrorOf(Resealed(sarn, [](auto& d) { d["legs"]["R0"]["stored"][1][2] = nullptr; })),
            "m.json: legs.R0.stored[1][2]: expected a number, got null");
  EXPECT_EQ(
      ErrorOf(Resealed(sarn, [](auto& d) { d["legs"]["R0"]["stored"] = 1; })),
      "m.json: legs.R0.stored: expected 3 gait slots (each null or N numbers), got an integer");
  // a size declared larger than the data is refused before its memory is taken
  EXPECT_EQ(
      ErrorOf(Resealed(
          sarn, [](auto& d) { d["legs"]["R2"]["sarn"]["params"]["reservoir"]["units"] = 100000; })),
      "m.json: legs.R2.sarn.reservoir.w_in: expected 100000 rows of 1 numbers, got an array "
      "of 8");
  EXPECT_EQ(ErrorOf(Resealed(sarn,
                             [](auto& d) {
                               d["legs"]["R2"]["sarn"]["params"]["reservoir"]["inputs"] = 2;
                               for (auto& row : d["legs"]["R2"]["sarn"]["reservoir"]["w_in"]) {
                                 row.push_back(0.5);
                               }
                             })),
            "m.json: legs.R2: the SARN forward model needs 1 input and 3 outputs, got 2 and 3");
}

TEST(ModelFile, TextFormatFilesNameTheConversionCommand) {
  EXPECT_EQ(ErrorOf("sarnwalk-forward-models 1\nkind sarn\nleg R0 3\nabc\nchecksum 00\n"),
            "m.json: forward models in the earlier text format, which this build does not read; "
            "convert them with: sarnwalk convert-model m.json NEW.json");
}

TEST(ModelFile, SavingMixedKindsIsRefused) {
  LegModels models = Trained(true);
  models[3] = std::make_unique<AdaptiveNeuronModel>();
  EXPECT_NE(testing::ErrorOf([&] { SerializeLegModels(models); }).find("mixed kinds"),
            std::string::npos);
  models[3] = nullptr;
  EXPECT_NE(testing::ErrorOf([&] { SerializeLegModels(models); }).find("(leg L0)"),
            std::string::npos);
}

struct Output {
  int exit_code = -1;
  std::string out;
};

// runs tools/model_file.py with the build's Python on `args`, capturing standard output.
Output RunPythonReader(const std::string& args) {
  const std::string cmd = std::string(SARNWALK_PYTHON) + " " + SARNWALK_SOURCE_DIR +
                          "/tools/model_file.py " + args + " 2>/dev/null";
  Output r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Python's standard library reads the file, recomputes its checksum and gets the same doubles.
TEST(ModelFile, PythonReadsTheFileAndChecksItsChecksum) {
  LegModels models = Trained(true);
  const auto path = std::filesystem::temp_directory_path() /
                    ("sarnwalk_model_file_py_" + std::to_string(::getpid()) + ".json");
  { std::ofstream(path) << SerializeLegModels(models); }
  const auto& r1 = dynamic_cast<const SarnForwardModel&>(*models[1]);
  const double p34 = r1.sarn().readout.p_matrix()(3, 4);
  const double stored = r1.stored_weights()(5, 1);
  const Output r = RunPythonReader(path.string() + " legs/R1/sarn/rls/p/3/4 legs/R1/stored/1/5 " +
                                   "legs/R1/stored/2 legs/R1/sarn/params/reservoir/seed");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, "sarn forward models, 6 legs, checksum ok\n" + PythonFloatText(p34) + "\n" +
                       PythonFloatText(stored) + "\nNone\n11\n");
  // the printed text reads back to the same double
  const size_t line = r.out.find('\n') + 1;
  EXPECT_EQ(std::stod(r.out.substr(line, r.out.find('\n', line) - line)), p34);
  std::string text = SerializeLegModels(models);
  text[text.find('.', text.find("\"w_rec\": [")) + 1] ^= 1;
  { std::ofstream(path) << text; }
  EXPECT_EQ(RunPythonReader(path.string()).exit_code, 1);
  std::filesystem::remove(path);
}

TEST(Registry, ListsEachKindOnceWithItsReflexRule) {
  EXPECT_EQ(ForwardModelNames(), "sarn, adaptive-neuron");
  EXPECT_EQ(ForwardModelNameList(), (std::vector<std::string>{"sarn", "adaptive-neuron"}));
  EXPECT_EQ(FindForwardModel("sarn").reflex_rule, "dead-band");
  EXPECT_EQ(FindForwardModel("adaptive-neuron").reflex_rule, "manoonpong2013");
  EXPECT_EQ(FindForwardModel(kDefaultForwardModel).name, "sarn");
  EXPECT_EQ(testing::ErrorOf([] { FindForwardModel("none"); }),
            "unknown forward model 'none'; valid: sarn, adaptive-neuron");
  ForwardModelParams params;
  for (const auto& entry : ForwardModelRegistry()) {
    EXPECT_FALSE(entry.doc.empty());
    const auto model = entry.make(params, 2);
    EXPECT_EQ(model->name(), entry.name);
    EXPECT_EQ(entry.from_json(model->ToJson(), "x")->ToJson(), model->ToJson());
  }
  // leg i draws its reservoir with seed + i
  const auto sarn = FindForwardModel("sarn").make(params, 2);
  EXPECT_EQ(dynamic_cast<const SarnForwardModel&>(*sarn).sarn().params.reservoir.seed,
            params.sarn.sarn.reservoir.seed + 2);
}

}  // namespace
}  // namespace sarnwalk::forward_model
