#include "sarnwalk/reservoir/serialize.h"

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/json_read.h"

namespace sarnwalk::reservoir {
namespace {

std::string Shape(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + " rows of " + std::to_string(cols) + " numbers";
}

// the numbers of a JSON array into `out` (its size checked by the caller).
template <class Out>
void ReadRow(const nlohmann::json& row, Out&& out, const std::string& where) {
  for (size_t i = 0; i < row.size(); ++i) {
    const nlohmann::json& v = row[i];
    out(static_cast<Eigen::Index>(i)) = v.is_number_float()
                                            ? v.get<double>()
                                            : JsonNumber(v, where + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

nlohmann::json MatrixToJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json VectorToJson(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Eigen::MatrixXd MatrixFromJson(const nlohmann::json& j, Eigen::Index rows, Eigen::Index cols,
                               const std::string& where) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != rows) {
    throw UserError(where + ": expected " + Shape(rows, cols) + ", got " + DescribeJson(j));
  }
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_array() || static_cast<Eigen::Index>(j[i].size()) != cols) {
      throw UserError(where + ": expected " + Shape(rows, cols) + ", got " + DescribeJson(j[i]) +
                      " in row " + std::to_string(i));
    }
  }
  Eigen::MatrixXd m(rows, cols);  // the data above holds every value: no larger than the file
  for (Eigen::Index i = 0; i < rows; ++i) {
    ReadRow(
        j[i], [&](Eigen::Index c) -> double& { return m(i, c); },
        where + "[" + std::to_string(i) + "]");
  }
  return m;
}

Eigen::VectorXd VectorFromJson(const nlohmann::json& j, Eigen::Index n, const std::string& where) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != n) {
    throw UserError(where + ": expected " + std::to_string(n) + " numbers, got " + DescribeJson(j));
  }
  Eigen::VectorXd v(n);
  ReadRow(
      j, [&](Eigen::Index i) -> double& { return v[i]; }, where);
  return v;
}

Sarn AssembleSarn(const SarnParts& parts, const std::string& where) {
  try {
    SarnParams params = parts.params;
    Validate(params);
    CheckReservoirParams(params.reservoir, "reservoir.");
    Reservoir res(params.reservoir, parts.weights);
    const int n = params.reservoir.units;
    if (parts.x.size() != n || parts.r.size() != n || !parts.x.allFinite() ||
        !parts.r.allFinite()) {
      throw UserError("reservoir.x and reservoir.r must hold " + std::to_string(n) +
                      " finite values each");
    }
    res.SetState(parts.x, parts.r);
    RlsReadout readout(n, params.outputs, params.rls);
    readout.SetState(parts.w_out, parts.p, parts.updates);
    return Sarn(params, std::move(res), std::move(readout));
  } catch (const UserError& e) {
    throw UserError(where + ": " + e.what());
  }
}

nlohmann::json SarnToJson(const Sarn& sarn) {
  SarnParams params = sarn.params;
  const Reservoir& res = sarn.reservoir;
  return {{"params", FieldsToJson(Flatten(params))},
          {"reservoir",
           {{"w_in", MatrixToJson(res.w_in())},
            {"w_rec", MatrixToJson(res.w_rec())},
            {"bias", VectorToJson(res.bias())},
            {"a", VectorToJson(res.a())},
            {"b", VectorToJson(res.b())},
            {"tau", VectorToJson(res.tau())},
            {"x", VectorToJson(res.x())},
            {"r", VectorToJson(res.r())}}},
          {"rls",
           {{"w_out", MatrixToJson(sarn.readout.weights())},
            {"p", MatrixToJson(sarn.readout.p_matrix())},
            {"updates", sarn.readout.updates()}}}};
}

Sarn SarnFromJson(const nlohmann::json& j, const std::string& where) {
  ExpectKeys(j, {"params", "reservoir", "rls"}, where);
  SarnParts parts;
  FieldsFromJson(j["params"], Flatten(parts.params), where + ".params");
  try {
    CheckReservoirParams(parts.params.reservoir, "reservoir.");
  } catch (const UserError& e) {
    throw UserError(where + ".params: " + e.what());
  }
  const int n = parts.params.reservoir.units, k = parts.params.reservoir.inputs;
  const nlohmann::json& res = j["reservoir"];
  const std::string at = where + ".reservoir";
  ExpectKeys(res, {"w_in", "w_rec", "bias", "a", "b", "tau", "x", "r"}, at);
  ReservoirWeights& w = parts.weights;
  w.w_in = MatrixFromJson(res["w_in"], n, k, at + ".w_in");
  w.w_rec = MatrixFromJson(res["w_rec"], n, n, at + ".w_rec");
  w.bias = VectorFromJson(res["bias"], n, at + ".bias");
  w.a = VectorFromJson(res["a"], n, at + ".a");
  w.b = VectorFromJson(res["b"], n, at + ".b");
  w.tau = VectorFromJson(res["tau"], n, at + ".tau");
  parts.x = VectorFromJson(res["x"], n, at + ".x");
  parts.r = VectorFromJson(res["r"], n, at + ".r");
  const nlohmann::json& rls = j["rls"];
  ExpectKeys(rls, {"w_out", "p", "updates"}, where + ".rls");
  parts.w_out = MatrixFromJson(rls["w_out"], n, parts.params.outputs, where + ".rls.w_out");
  parts.p = MatrixFromJson(rls["p"], n, n, where + ".rls.p");
  parts.updates = JsonInteger(rls["updates"], 0, 1LL << 62, where + ".rls.updates");
  return AssembleSarn(parts, where);
}

}  // namespace sarnwalk::reservoir
