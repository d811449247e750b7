#pragma once
// Saved forward models of the six legs: one JSON document (format version 2).
//
//   {"checksum": "fnv1a64:<16 hex digits>",
//    "format":   "sarnwalk-forward-models",
//    "kind":     "sarn" | "adaptive-neuron"          (a name of registry.h)
//    "legs":     {"L0": <model>, "L1": ..., "L2": ..., "R0": ..., "R1": ..., "R2": ...}
//    "version":  2}
//
// <model> is that kind's ForwardModel::ToJson() (sarn_forward_model.h, adaptive_neuron.h; the
// SARN itself in reservoir/serialize.h). Doubles are JSON numbers that read back to the same bits
// (common/json_text.h); null marks a value not stored (a gait slot not trained yet).
//
// The checksum is the FNV-1a 64 hash (common/serial.h) of the UTF-8 bytes of the canonical text of
// the document without its "checksum" member, as 16 lowercase hex digits after "fnv1a64:". The
// canonical text is Python's json.dumps(doc, sort_keys=True, separators=(",", ":")), so with the
// standard library alone:
//
//   doc = json.load(open(path)); want = doc.pop("checksum")
//   h = 0xcbf29ce484222325
//   for c in json.dumps(doc, sort_keys=True, separators=(",", ":")).encode():
//       h = ((h ^ c) * 0x100000001b3) % 2**64
//   assert want == "fnv1a64:%016x" % h
//
// (tools/model_file.py does this.) Files of the earlier text format ("sarnwalk-forward-models 1"
// on the first line) are refused with the command that converts them (legacy_model_file.h).
// File I/O is the caller's.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::forward_model {

inline constexpr std::string_view kModelFileFormat = "sarnwalk-forward-models";
inline constexpr int kModelFileVersion = 2;

// the document of the six models (checksum included); all must be of one registered kind.
nlohmann::json LegModelsToJson(const LegModels& models);

// the document as file text (common/json_text.h PrettyJson).
std::string SerializeLegModels(const LegModels& models);

// "fnv1a64:<16 hex digits>" of a document (its own "checksum" member left out).
std::string ModelFileChecksum(const nlohmann::json& doc);

// parses SerializeLegModels text; throws UserError naming `source` for text that is not JSON, a
// wrong format or version, a bad checksum, an unknown kind, a missing or unknown leg or key, and a
// malformed model (wrong type, shape or range, named by its place in the document).
LegModels DeserializeLegModels(std::string_view text, std::string_view source = "models");

}  // namespace sarnwalk::forward_model
