// Fuzzes the forward-model file parser (forward_model/model_file.h: DeserializeLegModels, as
// `run --model FILE`, `experiment --model FILE` and the model cache read it), and through it the
// JSON reading of common/json_read.h and every kind's model parser. A checksum almost never
// survives a random mutation, so each input is parsed twice:
//   1. as it is (JSON syntax, depth, format, version and checksum checks);
//   2. if it is a JSON object, with its checksum recomputed (kind, legs and every model's entries).
// An accepted file must save and load back to the same text, and its models must run. Any JSON
// document must also come back from its canonical text (common/json_text.h) as the same document.
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz/fuzz_util.h"
#include "fuzz/model_checks.h"
#include "sarnwalk/common/json_read.h"
#include "sarnwalk/common/json_text.h"
#include "sarnwalk/forward_model/model_file.h"

using namespace sarnwalk;

namespace {

void CheckModels(const std::string& text) {
  forward_model::LegModels models;
  if (fuzz::Accepts([&] { models = forward_model::DeserializeLegModels(text, "fuzz.json"); }))
    fuzz::CheckAcceptedModels(models, text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string text(fuzz::Text(data, size));
  CheckModels(text);
  nlohmann::json doc;
  if (!fuzz::Accepts([&] { doc = ParseJson(text, "fuzz.json"); })) return 0;
  std::string canonical;
  if (!fuzz::Accepts([&] { canonical = CanonicalJson(doc); }) ||
      nlohmann::json::parse(canonical) != doc) {
    fuzz::Fail("a JSON document does not come back from its canonical text", text);
  }
  if (doc.is_object()) {
    doc["checksum"] = forward_model::ModelFileChecksum(doc);
    CheckModels(PrettyJson(doc));
  }
  return 0;
}
