#pragma once
// The earlier forward-model file format (text, version 1), kept only to convert such files to the
// JSON format of model_file.h (`sarnwalk convert-model OLD NEW`); nothing else reads it. Layout:
//
//   sarnwalk-forward-models 1           magic and format version
//   kind sarn | adaptive-neuron
//   leg R0 <bytes>                      then <bytes> of that leg's payload, for R0 ... L2 in order
//   checksum <16 hex digits>            FNV-1a 64 (common/serial.h) of all preceding bytes
//
// SARN payload: "stored N 3" and N lines of 3 stored gait weights ("nan" = not stored), then the
// SARN as text: "sarnwalk-sarn 1"; "param <path> <value>" for every SarnParams field; "matrix
// <name> <rows> <cols>" and one line per row, or "vector <name> <n>" and one line, for
// reservoir.w_in, w_rec, bias, a, b, tau, x, r and rls.w_out, rls.p; "count rls.updates <T>";
// "checksum <16 hex digits>" of the SARN's own preceding bytes.
// Adaptive-neuron payload: one line per gait slot "slot g w_in w_rec b converged calm_ticks e_bar".
// Doubles are hexadecimal floats without the "0x" ("1.8p+1"), integers decimal.
#include <string_view>

#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::forward_model {

// true if `text` begins like the text format, "sarnwalk-forward-models <version>".
bool IsLegacyModelFile(std::string_view text);

// the six models of a text-format file; throws UserError naming `source` (and the leg and line)
// for a wrong magic, a bad checksum, a missing leg, an unknown kind or a malformed payload.
LegModels ParseLegacyModelFile(std::string_view text, std::string_view source);

}  // namespace sarnwalk::forward_model
