#include "sarnwalk/forward_model/model_file.h"

#include <nlohmann/json.hpp>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/common/json_read.h"
#include "sarnwalk/common/json_text.h"
#include "sarnwalk/common/serial.h"
#include "sarnwalk/forward_model/legacy_model_file.h"
#include "sarnwalk/forward_model/registry.h"

namespace sarnwalk::forward_model {
namespace {

constexpr std::string_view kChecksumPrefix = "fnv1a64:";

// the earlier text format is read only by the conversion command.
void RefuseTextFormat(std::string_view text, const std::string& src) {
  if (!IsLegacyModelFile(text)) return;
  throw UserError(src + ": forward models in the earlier text format, which this build does not " +
                  "read; convert them with: sarnwalk convert-model " + src + " NEW.json");
}

// format and version first (another version may have another layout), then the checksum.
void CheckHeader(const nlohmann::json& doc, const std::string& src) {
  const auto format = doc.is_object() ? doc.find("format") : doc.end();
  if (!doc.is_object() || format == doc.end() || *format != kModelFileFormat) {
    throw UserError(
        src + ": not a sarnwalk forward-model file (expected a JSON object with \"format\": \"" +
        std::string(kModelFileFormat) + "\")");
  }
  const long long version = JsonInteger(Member(doc, "version", src), 0, 1 << 30, src + ": version");
  if (version != kModelFileVersion) {
    throw UserError(src + ": format version " + std::to_string(version) +
                    " is not supported (this build reads version " +
                    std::to_string(kModelFileVersion) + ")");
  }
  const std::string& stored = JsonString(Member(doc, "checksum", src), src + ": checksum");
  const std::string computed = ModelFileChecksum(doc);
  if (stored != computed) {
    throw UserError(src + ": checksum mismatch: the file is corrupt (it says " + stored +
                    ", its content gives " + computed + ")");
  }
  ExpectKeys(doc, {"checksum", "format", "kind", "legs", "version"}, src);
}

}  // namespace

std::string ModelFileChecksum(const nlohmann::json& doc) {
  nlohmann::json content = doc;
  if (content.is_object()) content.erase("checksum");
  return std::string(kChecksumPrefix) + HexU64(Fnv1a64(CanonicalJson(content)));
}

nlohmann::json LegModelsToJson(const LegModels& models) {
  const std::string_view kind = models[0] ? models[0]->name() : "";
  nlohmann::json legs = nlohmann::json::object();
  for (int l = 0; l < kNumLegs; ++l) {
    if (!models[l] || models[l]->name() != kind) {
      throw UserError("cannot save forward models of mixed kinds or with a leg missing (leg " +
                      std::string(kLegNames[l]) + ")");
    }
    legs[std::string(kLegNames[l])] = models[l]->ToJson();
  }
  nlohmann::json doc = {{"format", kModelFileFormat},
                        {"version", kModelFileVersion},
                        {"kind", FindForwardModel(kind).name},
                        {"legs", std::move(legs)}};
  doc["checksum"] = ModelFileChecksum(doc);
  return doc;
}

std::string SerializeLegModels(const LegModels& models) {
  return PrettyJson(LegModelsToJson(models));
}

LegModels DeserializeLegModels(std::string_view text, std::string_view source) {
  const std::string src(source);
  RefuseTextFormat(text, src);
  const nlohmann::json doc = ParseJson(text, src);
  CheckHeader(doc, src);
  const std::string& kind = JsonString(doc["kind"], src + ": kind");
  const ForwardModelEntry* entry = nullptr;
  try {
    entry = &FindForwardModel(kind);
  } catch (const UserError& e) {
    throw UserError(src + ": " + e.what());
  }
  const nlohmann::json& legs = doc["legs"];
  ExpectKeys(legs, {kLegNames.begin(), kLegNames.end()}, src + ": legs");
  LegModels models;
  for (int l = 0; l < kNumLegs; ++l) {
    const std::string name(kLegNames[l]);
    models[l] = entry->from_json(legs[name], src + ": legs." + name);
  }
  return models;
}

}  // namespace sarnwalk::forward_model
