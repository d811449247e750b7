#include "sarnwalk/forward_model/legacy_model_file.h"

#include <gtest/gtest.h>

#include "sarnwalk/common/serial.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"
#include "sarnwalk/io/files.h"
#include "support/user_error.h"

namespace sarnwalk::forward_model {
namespace {

// files of the text format, as the earlier sarnwalk wrote them (also seeds of its fuzz target)
std::string Fixture(const std::string& name) {
  return io::ReadFile(std::string(SARNWALK_SOURCE_DIR) + "/fuzz/corpus/legacy_model_file/" + name);
}

std::string ErrorOf(std::string_view text) {
  return testing::ErrorOf([&] { ParseLegacyModelFile(text, "old.txt"); });
}

// the text before its final checksum line, with the right checksum line again.
std::string Resealed(const std::string& text) {
  const std::string body = text.substr(0, text.rfind("checksum "));
  return body + "checksum " + HexU64(Fnv1a64(body)) + "\n";
}

// the JSON file holds the very models the text file held: same values, same predictions.
TEST(LegacyModelFile, SarnFilesConvertExactly) {
  const std::string text = Fixture("sarn_units3.txt");
  ASSERT_TRUE(IsLegacyModelFile(text));
  LegModels old = ParseLegacyModelFile(text, "sarn_units3.txt");
  const auto& r0 = dynamic_cast<const SarnForwardModel&>(*old[0]);
  // the first stored row of R0 in the file: -1.0b3cef3ad19c8p+0 1.7cc1383438b58p+1 1.896f...
  EXPECT_EQ(r0.stored_weights()(0, 0), -0x1.0b3cef3ad19c8p+0);
  EXPECT_EQ(r0.stored_weights()(0, 1), 0x1.7cc1383438b58p+1);
  EXPECT_EQ(r0.sarn().params.reservoir.units, 3);
  EXPECT_EQ(r0.sarn().params.rls.forgetting, 0x1.ff7ced916872bp-1);
  LegModels converted = DeserializeLegModels(SerializeLegModels(old), "new.json");
  for (int l = 0; l < kNumLegs; ++l) {
    for (int g = 0; g < kNumGaitSlots; ++g) {
      old[l]->SelectGait(g);
      converted[l]->SelectGait(g);
      for (int t = 0; t < 50; ++t) {
        const double u = t % 20 < 4 ? 0.8 : -1.0;
        ASSERT_EQ(old[l]->Predict(u), converted[l]->Predict(u)) << l << " " << g;
      }
    }
  }
}

TEST(LegacyModelFile, AdaptiveNeuronFilesConvertExactly) {
  LegModels old = ParseLegacyModelFile(Fixture("adaptive_neuron.txt"), "adaptive_neuron.txt");
  // R0's first slot line: slot 0 1.4f77d3edd731dp-2 1.442df9720949fp-1 -1.438c7d97f960fp-4 0 32 ...
  const auto& w = dynamic_cast<const AdaptiveNeuronModel&>(*old[0]).weights(0);
  EXPECT_EQ(w.w_in, 0x1.4f77d3edd731dp-2);
  EXPECT_EQ(w.w_rec, 0x1.442df9720949fp-1);
  EXPECT_EQ(w.b, -0x1.438c7d97f960fp-4);
  EXPECT_FALSE(w.converged);
  EXPECT_EQ(w.calm_ticks, 32);
  EXPECT_EQ(w.e_bar, 0x1.e3777b0b3e828p-8);
  const LegModels converted = DeserializeLegModels(SerializeLegModels(old), "new.json");
  EXPECT_EQ(SerializeLegModels(converted), SerializeLegModels(old));
}

TEST(LegacyModelFile, OnlyTheTextFormatIsRecognized) {
  EXPECT_TRUE(IsLegacyModelFile("sarnwalk-forward-models 1\nkind sarn\n"));
  EXPECT_TRUE(IsLegacyModelFile("sarnwalk-forward-models 2\n"));
  EXPECT_FALSE(IsLegacyModelFile("{\"format\": \"sarnwalk-forward-models\"}"));
  EXPECT_FALSE(IsLegacyModelFile("sarnwalk-forward-models\n"));
}

TEST(LegacyModelFile, CorruptTruncatedAndMalformedFilesAreClearErrors) {
  const std::string text = Fixture("adaptive_neuron.txt");
  EXPECT_EQ(ErrorOf(Fixture("truncated.txt")), "old.txt: checksum line missing (truncated file?)");
  EXPECT_EQ(ErrorOf(Fixture("version2.txt")), "old.txt: checksum mismatch: the file is corrupt");
  std::string flipped = text;
  flipped[text.find("slot 1 ") + 9] ^= 1;
  EXPECT_EQ(ErrorOf(flipped), "old.txt: checksum mismatch: the file is corrupt");
  std::string version = text;
  version.replace(0, 25, "sarnwalk-forward-models 2");
  EXPECT_EQ(ErrorOf(Resealed(version)), "old.txt:1: text format version 2 is not supported");
  std::string kind = text;
  kind.replace(kind.find("kind adaptive-neuron"), 20, "kind lstm");
  EXPECT_EQ(ErrorOf(Resealed(kind)), "old.txt:2: unknown kind 'lstm'");
  const std::string cut = text.substr(0, text.find("leg L0 ")) + "checksum 0\n";
  EXPECT_EQ(ErrorOf(Resealed(cut)), "old.txt:14: unexpected end, expected 'leg L0 <bytes>'");
  std::string bad = text;
  bad.replace(bad.find("slot 0 1.4f77"), 13, "slot 0 zz.4f7");
  EXPECT_EQ(ErrorOf(Resealed(bad)),
            "old.txt (leg R0):1: expected a finite hexadecimal floating-point number, got "
            "'zz.4f7d3edd731dp-2'");
  std::string bytes = text;
  bytes.replace(bytes.find("leg L2 262"), 10, "leg L2 999");
  EXPECT_EQ(ErrorOf(Resealed(bytes)),
            "old.txt:23: leg L2: 999 bytes declared, more than the file holds");
}

}  // namespace
}  // namespace sarnwalk::forward_model
