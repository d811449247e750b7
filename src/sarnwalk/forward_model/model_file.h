#pragma once
// Saved forward models of the six legs: a versioned, self-describing text file (format version 1).
//
//   sarnwalk-forward-models 1           magic and format version
//   kind sarn | adaptive-neuron         which model
//   leg R0 <bytes>                      then <bytes> of that leg's payload, for R0 ... L2 in order
//   ...
//   checksum <16 hex digits>            FNV-1a 64 of all preceding bytes
//
// SARN payload: "stored N 3", N lines of the stored gait weights (hex floats, "nan" = not stored),
// then the SARN itself (reservoir/serialize.h, with its own magic, version and checksum).
// Adaptive-neuron payload: one line per gait slot "slot g w_in w_rec b converged calm e_bar".
// Doubles are hexadecimal floats, so a round trip is exact. File I/O is the caller's.
#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::forward_model {

inline constexpr std::string_view kModelFileMagic = "sarnwalk-forward-models";
inline constexpr int kModelFileVersion = 1;

// the six models as text; all must be of one kind ("sarn" or "adaptive-neuron").
std::string SerializeLegModels(const LegModels& models);

// parses SerializeLegModels text; throws UserError naming `source` for a wrong magic or version, a
// bad checksum, a missing leg, an unknown kind or a malformed payload.
LegModels DeserializeLegModels(std::string_view text, std::string_view source = "models");

}  // namespace sarnwalk::forward_model
