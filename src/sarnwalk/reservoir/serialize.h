#pragma once
// A trained SARN (reservoir + RLS readout, sarn.h) as JSON, exact to the bit (doubles as JSON
// numbers, common/json_text.h), for the forward-model files (forward_model/model_file.h):
//
//   {"params":    every SarnParams field (incl. the seed), nested by section:
//                 {"outputs": 3, "reservoir": {"units": 30, ...}, "rls": {"delta": ..., ...}},
//    "reservoir": {"w_in": N x K, "w_rec": N x N, "bias", "a", "b", "tau", "x", "r": N each},
//    "rls":       {"w_out": N x M, "p": N x N, "updates": T}}
//
// A matrix is an array of its rows, each an array of numbers; a vector an array of numbers. The
// shapes follow from the params (N = units, K = inputs, M = outputs); data of another shape is
// refused before any matrix is allocated, so a file cannot ask for more memory than it holds.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>

#include "sarnwalk/reservoir/sarn.h"

namespace sarnwalk::reservoir {

// rows x cols as an array of rows; a vector as an array of numbers.
nlohmann::json MatrixToJson(const Eigen::MatrixXd& m);
nlohmann::json VectorToJson(const Eigen::VectorXd& v);

// an array of `rows` arrays of `cols` numbers, or `n` numbers; UserError naming `where` otherwise
// ("m.json: legs.R0.sarn.reservoir.w_rec: expected 30 rows of 30 numbers, got an array of 29").
Eigen::MatrixXd MatrixFromJson(const nlohmann::json& j, Eigen::Index rows, Eigen::Index cols,
                               const std::string& where);
Eigen::VectorXd VectorFromJson(const nlohmann::json& j, Eigen::Index n, const std::string& where);

// everything a saved SARN is made of, before its checks.
struct SarnParts {
  SarnParams params;
  ReservoirWeights weights;
  Eigen::VectorXd x, r;      // reservoir state (N each)
  Eigen::MatrixXd w_out, p;  // readout weights (N x M) and inverse correlation (N x N)
  long long updates = 0;     // RLS updates so far
};

// checks the parts (params' ranges, shapes, finite values, a > 0, tau in range) and builds the
// SARN; throws UserError "<where>: <problem>".
Sarn AssembleSarn(const SarnParts& parts, const std::string& where);

// the SARN in the layout above.
nlohmann::json SarnToJson(const Sarn& sarn);

// parses SarnToJson's layout; throws UserError naming `where` (the file and the place in it) for a
// missing, unknown, mistyped or out-of-range entry, a shape that does not match the params, or
// values the SARN refuses.
Sarn SarnFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace sarnwalk::reservoir
