#include "sarnwalk/forward_model/model_file.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/common/serial.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"
#include "sarnwalk/reservoir/serialize.h"

namespace sarnwalk::forward_model {
namespace {

std::string SarnPayload(const SarnForwardModel& m) {
  const Eigen::MatrixXd& w = m.stored_weights();
  std::string out = "stored " + std::to_string(w.rows()) + " " + std::to_string(w.cols()) + "\n";
  for (Eigen::Index r = 0; r < w.rows(); ++r) {
    for (Eigen::Index c = 0; c < w.cols(); ++c) {
      if (c) out += " ";
      if (std::isnan(w(r, c))) {
        out += "nan";
      } else {
        AppendHexDouble(out, w(r, c));
      }
    }
    out += "\n";
  }
  return out + reservoir::SerializeSarn(m.sarn());
}

std::string NeuronPayload(const AdaptiveNeuronModel& m) {
  std::string out;
  for (int g = 0; g < kNumGaitSlots; ++g) {
    const auto& w = m.weights(g);
    out += "slot " + std::to_string(g);
    for (double v : {w.w_in, w.w_rec, w.b}) {
      out += " ";
      AppendHexDouble(out, v);
    }
    out += std::string(" ") + (w.converged ? "1" : "0") + " " + std::to_string(w.calm_ticks) + " ";
    AppendHexDouble(out, w.e_bar);
    out += "\n";
  }
  return out;
}

// reads one line of text at pos; false at the end.
bool NextLine(std::string_view text, size_t& pos, std::string_view& line) {
  if (pos >= text.size()) return false;
  size_t end = text.find('\n', pos);
  if (end == std::string_view::npos) end = text.size();
  line = text.substr(pos, end - pos);
  pos = end + 1;
  return true;
}

std::vector<std::string> Tokens(std::string_view line) {
  std::vector<std::string> t;
  std::istringstream in{std::string(line)};
  for (std::string s; in >> s;) t.push_back(s);
  return t;
}

std::unique_ptr<ForwardModel> ParseSarn(std::string_view payload, const std::string& where) {
  size_t pos = 0;
  std::string_view line;
  auto fail = [&](const std::string& what) -> void { throw UserError(where + ": " + what); };
  if (!NextLine(payload, pos, line)) fail("empty payload");
  const auto head = Tokens(line);
  if (head.size() != 3 || head[0] != "stored") fail("expected 'stored N 3'");
  const int rows = std::atoi(head[1].c_str()), cols = std::atoi(head[2].c_str());
  if (rows < 1 || rows > 100000 || cols != kNumGaitSlots) fail("bad stored-weights shape");
  Eigen::MatrixXd stored(rows, cols);
  for (int r = 0; r < rows; ++r) {
    if (!NextLine(payload, pos, line)) fail("stored weights truncated");
    const auto t = Tokens(line);
    if (static_cast<int>(t.size()) != cols) fail("stored weights row " + std::to_string(r));
    for (int c = 0; c < cols; ++c) {
      double v = 0;
      if (t[c] == "nan") {
        v = std::nan("");
      } else if (!ParseHexDouble(t[c], v) || !std::isfinite(v)) {
        fail("malformed stored weight '" + t[c] + "'");
      }
      stored(r, c) = v;
    }
  }
  reservoir::Sarn sarn = reservoir::DeserializeSarn(payload.substr(pos), where);
  SarnModelParams params;
  params.sarn = sarn.params;
  return std::make_unique<SarnForwardModel>(params, std::move(sarn), std::move(stored));
}

std::unique_ptr<ForwardModel> ParseNeuron(std::string_view payload, const std::string& where) {
  auto model = std::make_unique<AdaptiveNeuronModel>();
  size_t pos = 0;
  std::string_view line;
  for (int g = 0; g < kNumGaitSlots; ++g) {
    if (!NextLine(payload, pos, line)) throw UserError(where + ": slot " + std::to_string(g) + " missing");
    const auto t = Tokens(line);
    AdaptiveNeuronModel::Weights w;
    if (t.size() != 8 || t[0] != "slot" || t[1] != std::to_string(g) || !ParseHexDouble(t[2], w.w_in) ||
        !ParseHexDouble(t[3], w.w_rec) || !ParseHexDouble(t[4], w.b) ||
        !ParseHexDouble(t[7], w.e_bar) || (t[5] != "0" && t[5] != "1")) {
      throw UserError(where + ": malformed slot line '" + std::string(line) + "'");
    }
    if (!std::isfinite(w.w_in) || !std::isfinite(w.w_rec) || !std::isfinite(w.b) ||
        !std::isfinite(w.e_bar)) {
      throw UserError(where + ": slot " + std::to_string(g) + " has a non-finite weight");
    }
    const auto calm = std::from_chars(t[6].data(), t[6].data() + t[6].size(), w.calm_ticks);
    if (calm.ec != std::errc() || calm.ptr != t[6].data() + t[6].size() || w.calm_ticks < 0) {
      throw UserError(where + ": malformed slot line '" + std::string(line) + "'");
    }
    w.converged = t[5] == "1";
    model->SetWeights(g, w);
  }
  return model;
}

}  // namespace

std::string SerializeLegModels(const LegModels& models) {
  const std::string kind(models[0]->name());
  std::string out = std::string(kModelFileMagic) + " " + std::to_string(kModelFileVersion) + "\n";
  out += "kind " + kind + "\n";
  for (int l = 0; l < kNumLegs; ++l) {
    const ForwardModel& m = *models[l];
    std::string payload;
    if (const auto* s = dynamic_cast<const SarnForwardModel*>(&m)) {
      payload = SarnPayload(*s);
    } else if (const auto* n = dynamic_cast<const AdaptiveNeuronModel*>(&m)) {
      payload = NeuronPayload(*n);
    }
    if (payload.empty() || m.name() != kind) {
      throw UserError("cannot save forward models of mixed or unknown kinds");
    }
    out += "leg " + std::string(kLegNames[l]) + " " + std::to_string(payload.size()) + "\n" + payload;
  }
  out += "checksum " + HexU64(Fnv1a64(out)) + "\n";
  return out;
}

LegModels DeserializeLegModels(std::string_view text, std::string_view source) {
  const std::string src(source);
  auto fail = [&](const std::string& what) { throw UserError(src + ": " + what); };
  size_t pos = 0;
  std::string_view line;
  if (!NextLine(text, pos, line)) fail("empty file");
  const auto magic = Tokens(line);
  if (magic.size() != 2 || magic[0] != kModelFileMagic) {
    fail("not a sarnwalk forward-model file (expected '" + std::string(kModelFileMagic) + " " +
         std::to_string(kModelFileVersion) + "')");
  }
  if (magic[1] != std::to_string(kModelFileVersion)) {
    fail("format version " + magic[1] + " is not supported (this build reads version " +
         std::to_string(kModelFileVersion) + ")");
  }
  // the checksum covers everything before its own line
  const size_t ck = text.rfind("checksum ");
  if (ck == std::string_view::npos) fail("checksum line missing (truncated file?)");
  const auto ck_tokens = Tokens(text.substr(ck));
  if (ck_tokens.size() != 2 || ck_tokens[1] != HexU64(Fnv1a64(text.substr(0, ck)))) {
    fail("checksum mismatch: the file is corrupt");
  }
  if (!NextLine(text, pos, line)) fail("kind missing");
  const auto kind = Tokens(line);
  if (kind.size() != 2 || kind[0] != "kind" || (kind[1] != "sarn" && kind[1] != "adaptive-neuron")) {
    fail("expected 'kind sarn' or 'kind adaptive-neuron', got '" + std::string(line) + "'");
  }
  LegModels models;
  for (int l = 0; l < kNumLegs; ++l) {
    if (!NextLine(text, pos, line)) fail("leg " + std::string(kLegNames[l]) + " missing");
    const auto head = Tokens(line);
    size_t bytes = 0;
    if (head.size() != 3 || head[0] != "leg" || head[1] != kLegNames[l] ||
        std::from_chars(head[2].data(), head[2].data() + head[2].size(), bytes).ec != std::errc() ||
        pos + bytes > ck) {
      fail("expected 'leg " + std::string(kLegNames[l]) + " <bytes>', got '" + std::string(line) + "'");
    }
    const std::string where = src + " (leg " + std::string(kLegNames[l]) + ")";
    const std::string_view payload = text.substr(pos, bytes);
    models[l] = kind[1] == "sarn" ? ParseSarn(payload, where) : ParseNeuron(payload, where);
    pos += bytes;
  }
  return models;
}

}  // namespace sarnwalk::forward_model
