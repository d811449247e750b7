#pragma once
// Save and load a trained SARN (reservoir + RLS readout, sarn.h) as versioned, self-describing
// text. Every double is written as a C99 hexadecimal float (std::to_chars hex), so a round trip
// is exact to the bit. Layout (format version 1):
//
//   sarnwalk-sarn 1                                  magic and format version
//   param reservoir.units 30                         every SarnParams field (incl. seed), by path
//   ...
//   matrix reservoir.w_in 30 1                       name, rows, cols; then one line per row
//   <row values>
//   matrix reservoir.w_rec 30 30 / vector reservoir.bias, .a, .b, .tau, .x, .r 30
//   matrix rls.w_out 30 3 / matrix rls.p 30 30 / count rls.updates T
//   checksum <16 hex digits>                         FNV-1a 64 of all preceding bytes
//
// File I/O is the caller's (io::WriteFileAtomic / io::ReadFile).
#include <string>
#include <string_view>

#include "sarnwalk/reservoir/sarn.h"

namespace sarnwalk::reservoir {

inline constexpr std::string_view kSarnMagic = "sarnwalk-sarn";
inline constexpr int kSarnFormatVersion = 1;

// the model as text (params, weights, state, readout).
std::string SerializeSarn(const Sarn& sarn);

// parses SerializeSarn text; throws UserError for a wrong magic or version, a bad checksum,
// a missing, unknown or malformed entry, shapes that do not match the params, or invalid values.
// `source` names the text in messages (a file path).
Sarn DeserializeSarn(std::string_view text, std::string_view source = "model");

}  // namespace sarnwalk::reservoir
