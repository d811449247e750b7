// Fuzzes the parser of the earlier text format of forward-model files
// (forward_model/legacy_model_file.h: ParseLegacyModelFile, as `sarnwalk convert-model` reads it).
// The format has a checksum over the file and one over each SARN in it, which random mutations
// almost never keep right; so each input is parsed twice:
//   1. as it is (the checksum checks themselves);
//   2. repaired: every "leg NAME BYTES" line's byte count, every SARN's checksum and the final
//      checksum recomputed (the kind, leg and payload parsing, every entry of the SARN text).
// An accepted file must convert to a JSON model file that loads back, and its models must run.
#include <string>
#include <vector>

#include "fuzz/fuzz_util.h"
#include "fuzz/model_checks.h"
#include "sarnwalk/common/serial.h"
#include "sarnwalk/forward_model/legacy_model_file.h"
#include "sarnwalk/forward_model/model_file.h"

using namespace sarnwalk;

namespace {

// text with its last line replaced by the right checksum line.
std::string WithChecksum(std::string_view text) {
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
      payload = payload.substr(0, sarn) + WithChecksum(std::string_view(payload).substr(sarn));
    }
    out += std::string(head) + " " + std::to_string(payload.size()) + "\n" + payload;
  }
  if (!out.empty() && out.back() != '\n') out += '\n';
  return out + "checksum " + HexU64(Fnv1a64(out)) + "\n";
}

void CheckModels(const std::string& text) {
  forward_model::LegModels models;
  if (fuzz::Accepts([&] { models = forward_model::ParseLegacyModelFile(text, "fuzz.txt"); }))
    fuzz::CheckAcceptedModels(models, text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string_view text = fuzz::Text(data, size);
  CheckModels(std::string(text));
  CheckModels(Repaired(text));
  return 0;
}
