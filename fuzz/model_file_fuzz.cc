// Fuzzes the forward-model file parser (forward_model/model_file.h: DeserializeLegModels, as
// `run --model FILE` and the model cache read it) and the SARN parser inside it
// (reservoir/serialize.h: DeserializeSarn). Both formats end in a checksum, which random mutations
// almost never keep right; so each input is parsed three ways:
//   1. as it is (the checksum checks themselves);
//   2. as a model file repaired: every "leg NAME BYTES" line's byte count, every SARN payload's
//      checksum and the final checksum recomputed (the kind, leg and payload parsing);
//   3. as a single SARN with its checksum line recomputed (every entry of the SARN format).
// An accepted model file must save and load back to the same text, and its models must run.
#include <optional>
#include <string>
#include <vector>

#include "fuzz/fuzz_util.h"
#include "sarnwalk/common/serial.h"
#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/reservoir/serialize.h"

using namespace sarnwalk;

namespace {

// text with its last line replaced by the right SARN checksum line.
std::string WithSarnChecksum(std::string_view text) {
  const size_t nl = text.find_last_of('\n', text.size() > 1 ? text.size() - 2 : 0);
  std::string body(text.substr(0, nl == std::string_view::npos ? 0 : nl + 1));
  return body + "checksum " + HexU64(Fnv1a64(body)) + "\n";
}

// a model file with right byte counts and checksums: the lines up to the first "leg " line, then
// each "leg NAME ..." line with the byte count of the lines up to the next one (a SARN in them with
// its last "checksum " line recomputed), up to the last "checksum " line, which is recomputed.
std::string Repaired(std::string_view text) {
  std::vector<std::string_view> lines;
  for (size_t pos = 0; pos < text.size();) {
    size_t end = text.find('\n', pos);
    end = end == std::string_view::npos ? text.size() : end + 1;
    lines.push_back(text.substr(pos, end - pos));
    pos = end;
  }
  size_t last = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].starts_with("checksum ")) last = i;
  }
  std::string out;
  size_t i = 0;
  for (; i < last && !lines[i].starts_with("leg "); ++i) out += lines[i];
  while (i < last) {
    std::string_view head = lines[i];
    head = head.substr(0, head.find_last_of(' '));  // "leg NAME"
    std::string payload;
    for (++i; i < last && !lines[i].starts_with("leg "); ++i) payload += lines[i];
    if (!payload.empty() && payload.back() != '\n') payload += '\n';
    const size_t sarn = payload.find("sarnwalk-sarn");
    const size_t ck = payload.rfind("checksum ");
    if (sarn != std::string::npos && ck != std::string::npos && ck > sarn) {
      payload = payload.substr(0, sarn) + WithSarnChecksum(std::string_view(payload).substr(sarn));
    }
    out += std::string(head) + " " + std::to_string(payload.size()) + "\n" + payload;
  }
  if (!out.empty() && out.back() != '\n') out += '\n';
  return out + "checksum " + HexU64(Fnv1a64(out)) + "\n";
}

void CheckModels(const std::string& text) {
  forward_model::LegModels models;
  if (!fuzz::Accepts([&] { models = forward_model::DeserializeLegModels(text, "fuzz.txt"); })) return;
  std::string saved, again;
  if (!fuzz::Accepts([&] {
        saved = forward_model::SerializeLegModels(models);
        again = forward_model::SerializeLegModels(forward_model::DeserializeLegModels(saved));
      })) {
    fuzz::Fail("an accepted model file does not save and load back", text);
  }
  if (saved != again) fuzz::Fail("a saved model file loads back to other models", saved);
  for (auto& m : models) {
    m->ResetState();
    for (int slot = 0; slot < forward_model::kNumGaitSlots; ++slot) {
      m->SelectGait(slot);
      for (int t = 0; t < 3; ++t) (void)m->Predict(0.5 * t - 0.5);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string_view text = fuzz::Text(data, size);
  CheckModels(std::string(text));
  CheckModels(Repaired(text));
  const std::string sarn_text = WithSarnChecksum(text);
  std::optional<reservoir::Sarn> sarn;
  if (fuzz::Accepts([&] { sarn.emplace(reservoir::DeserializeSarn(sarn_text, "fuzz.sarn")); })) {
    const std::string saved = reservoir::SerializeSarn(*sarn);
    std::string again;
    if (!fuzz::Accepts([&] { again = reservoir::SerializeSarn(reservoir::DeserializeSarn(saved)); })) {
      fuzz::Fail("an accepted SARN does not save and load back", saved);
    }
    if (saved != again) fuzz::Fail("a saved SARN loads back to another SARN", saved);
  }
  return 0;
}
