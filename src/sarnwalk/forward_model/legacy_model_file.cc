#include "sarnwalk/forward_model/legacy_model_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sarnwalk/common/amos2.h"
#include "sarnwalk/common/error.h"
#include "sarnwalk/common/serial.h"
#include "sarnwalk/forward_model/adaptive_neuron.h"
#include "sarnwalk/forward_model/sarn_forward_model.h"
#include "sarnwalk/reservoir/serialize.h"

namespace sarnwalk::forward_model {
namespace {

constexpr std::string_view kMagic = "sarnwalk-forward-models";
constexpr std::string_view kSarnMagic = "sarnwalk-sarn";

// the lines of a text as whitespace-separated tokens, with line numbers for messages.
class Lines {
 public:
  Lines(std::string_view text, std::string where) : text_(text), where_(std::move(where)) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw UserError(where_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  // the next line that has a token; false at the end.
  bool Next(std::vector<std::string_view>& tokens) {
    tokens.clear();
    while (tokens.empty() && pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      for (size_t i = pos_; i < end;) {
        while (i < end && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\r')) ++i;
        size_t j = i;
        while (j < end && text_[j] != ' ' && text_[j] != '\t' && text_[j] != '\r') ++j;
        if (j > i) tokens.push_back(text_.substr(i, j - i));
        i = j;
      }
      pos_ = end + 1;
      ++line_no_;
    }
    return !tokens.empty();
  }
  // the next line, which must exist and have `count` tokens, the first `head` (if not empty).
  std::vector<std::string_view> Expect(size_t count, std::string_view head,
                                       const std::string& what) {
    std::vector<std::string_view> t;
    if (!Next(t)) Fail("unexpected end, expected " + what);
    if (t.size() != count || (!head.empty() && t[0] != head)) Fail("expected " + what);
    return t;
  }
  double Hex(std::string_view t) const {
    double v = 0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::hex);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(v)) {
      Fail("expected a finite hexadecimal floating-point number, got '" + std::string(t) + "'");
    }
    return v;
  }
  long long Integer(std::string_view t, long long lo, long long hi) const {
    long long v = 0;
    const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size() || v < lo || v > hi) {
      Fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "], got '" + std::string(t) + "'");
    }
    return v;
  }
  size_t pos() const { return std::min(pos_, text_.size()); }
  size_t remaining() const { return text_.size() - pos(); }
  // moves past `bytes` bytes (at most the rest of the text), counting their lines.
  void Skip(size_t bytes) {
    const size_t end = pos() + std::min(bytes, remaining());
    for (size_t i = pos(); i < end; ++i) line_no_ += text_[i] == '\n';
    pos_ = end;
  }

 private:
  std::string_view text_;
  std::string where_;
  size_t pos_ = 0;
  int line_no_ = 0;
};

// the text before its last "checksum <hex>" line, whose FNV-1a 64 it must be; throws otherwise.
std::string_view CheckedBody(std::string_view text, const std::string& where) {
  std::string_view body = text;
  while (!body.empty() && (body.back() == '\n' || body.back() == '\r' || body.back() == ' ')) {
    body.remove_suffix(1);
  }
  const size_t nl = body.rfind('\n');
  const std::string_view last = nl == std::string_view::npos ? body : body.substr(nl + 1);
  if (!last.starts_with("checksum ")) {
    throw UserError(where + ": checksum line missing (truncated file?)");
  }
  const std::string_view covered = text.substr(0, nl == std::string_view::npos ? 0 : nl + 1);
  if (last.substr(9) != HexU64(Fnv1a64(covered))) {
    throw UserError(where + ": checksum mismatch: the file is corrupt");
  }
  return covered;
}

// one "param <path> <value>" line into its field.
void ReadParam(Lines& in, const std::vector<std::string_view>& tok,
               const std::vector<FieldRef>& fields, std::set<std::string>& seen) {
  if (tok.size() != 3) in.Fail("expected 'param <path> <value>'");
  const std::string path(tok[1]);
  const FieldRef* f = nullptr;
  for (const auto& field : fields) f = field.path == path ? &field : f;
  if (f == nullptr) in.Fail("unknown param " + path);
  if (!seen.insert(path).second) in.Fail("duplicate param " + path);
  if (f->kind == FieldKind::kDouble) {
    *static_cast<double*>(f->ptr) = in.Hex(tok[2]);
    return;
  }
  try {
    f->SetFromText(tok[2]);
  } catch (const UserError& e) {
    in.Fail(e.what());
  }
}

// a "matrix <name> <rows> <cols>" or "vector <name> <n>" block and its values.
void ReadBlock(Lines& in, const std::vector<std::string_view>& tok,
               std::map<std::string, std::pair<bool, Eigen::MatrixXd>>& blocks) {
  const bool vector = tok[0] == "vector";
  if (tok.size() != (vector ? 3u : 4u)) {
    in.Fail(vector ? "expected 'vector <name> <n>'" : "expected 'matrix <name> <rows> <cols>'");
  }
  const std::string name(tok[1]);
  const long long rows = in.Integer(tok[2], 0, 1000000);
  const long long cols = vector ? 1 : in.Integer(tok[3], 0, 1000000);
  // each value takes at least two bytes ("x "): a size the rest of the text cannot hold is
  // refused before its memory is taken
  if (rows * cols > static_cast<long long>(in.remaining() / 2)) {
    in.Fail(name + ": " + std::to_string(rows) + " x " + std::to_string(cols) +
            " values declared, more than the rest of the file holds");
  }
  Eigen::MatrixXd m(rows, cols);
  const long long lines = vector ? 1 : rows, per_line = vector ? rows : cols;
  for (long long i = 0; i < lines; ++i) {
    const auto row = in.Expect(per_line, "", std::to_string(per_line) + " values of " + name);
    for (long long j = 0; j < per_line; ++j) (vector ? m(j, 0) : m(i, j)) = in.Hex(row[j]);
  }
  if (!blocks.emplace(name, std::make_pair(vector, std::move(m))).second) {
    in.Fail("duplicate block " + name);
  }
}

reservoir::Sarn ParseSarnText(std::string_view text, const std::string& where) {
  Lines in(CheckedBody(text, where), where);
  const auto magic = in.Expect(2, kSarnMagic, "'" + std::string(kSarnMagic) + " 1'");
  if (magic[1] != "1")
    in.Fail("SARN format version " + std::string(magic[1]) + " is not supported");
  reservoir::SarnParts parts;
  const auto fields = Flatten(parts.params);
  std::set<std::string> seen;
  std::map<std::string, std::pair<bool, Eigen::MatrixXd>> blocks;  // name -> (vector?, values)
  long long updates = -1;
  for (std::vector<std::string_view> tok; in.Next(tok);) {
    if (tok[0] == "param") {
      ReadParam(in, tok, fields, seen);
    } else if (tok[0] == "matrix" || tok[0] == "vector") {
      ReadBlock(in, tok, blocks);
    } else if (tok[0] == "count" && tok.size() == 3 && tok[1] == "rls.updates") {
      updates = in.Integer(tok[2], 0, 1LL << 62);
    } else {
      in.Fail("unknown entry '" + std::string(tok[0]) + "'");
    }
  }
  for (const auto& f : fields) {
    if (!seen.count(f.path)) throw UserError(where + ": missing param " + f.path);
  }
  if (updates < 0) throw UserError(where + ": missing 'count rls.updates'");
  auto take = [&](const std::string& name, bool vector) {
    auto it = blocks.find(name);
    if (it == blocks.end() || it->second.first != vector) {
      throw UserError(where + ": missing " + (vector ? "vector " : "matrix ") + name);
    }
    Eigen::MatrixXd m = std::move(it->second.second);
    blocks.erase(it);
    return m;
  };
  parts.weights.w_in = take("reservoir.w_in", false);
  parts.weights.w_rec = take("reservoir.w_rec", false);
  parts.weights.bias = take("reservoir.bias", true);
  parts.weights.a = take("reservoir.a", true);
  parts.weights.b = take("reservoir.b", true);
  parts.weights.tau = take("reservoir.tau", true);
  parts.x = take("reservoir.x", true);
  parts.r = take("reservoir.r", true);
  parts.w_out = take("rls.w_out", false);
  parts.p = take("rls.p", false);
  if (!blocks.empty()) throw UserError(where + ": unknown block " + blocks.begin()->first);
  parts.updates = updates;
  return reservoir::AssembleSarn(parts, where);
}

std::unique_ptr<ForwardModel> ParseSarnPayload(std::string_view payload, const std::string& where) {
  Lines in(payload, where);
  const auto head = in.Expect(3, "stored", "'stored N 3'");
  const long long rows = in.Integer(head[1], 1, 100000);
  in.Integer(head[2], kNumGaitSlots, kNumGaitSlots);
  Eigen::MatrixXd stored(rows, kNumGaitSlots);
  for (long long r = 0; r < rows; ++r) {
    const auto t = in.Expect(kNumGaitSlots, "", "stored weights row " + std::to_string(r));
    for (int c = 0; c < kNumGaitSlots; ++c)
      stored(r, c) = t[c] == "nan" ? std::nan("") : in.Hex(t[c]);
  }
  return SarnForwardModel::Loaded(ParseSarnText(payload.substr(in.pos()), where), std::move(stored),
                                  where);
}

std::unique_ptr<ForwardModel> ParseNeuronPayload(std::string_view payload,
                                                 const std::string& where) {
  auto model = std::make_unique<AdaptiveNeuronModel>();
  Lines in(payload, where);
  for (int g = 0; g < kNumGaitSlots; ++g) {
    const auto t =
        in.Expect(8, "slot", "'slot " + std::to_string(g) + " w_in w_rec b converged calm e_bar'");
    in.Integer(t[1], g, g);
    AdaptiveNeuronModel::Weights w;
    w.w_in = in.Hex(t[2]);
    w.w_rec = in.Hex(t[3]);
    w.b = in.Hex(t[4]);
    w.converged = in.Integer(t[5], 0, 1) == 1;
    w.calm_ticks = static_cast<int>(in.Integer(t[6], 0, 1 << 30));
    w.e_bar = in.Hex(t[7]);
    model->SetWeights(g, w);
  }
  return model;
}

// the payload parsers of the kinds this format had.
using PayloadParser = std::unique_ptr<ForwardModel> (*)(std::string_view, const std::string&);
constexpr std::pair<std::string_view, PayloadParser> kPayloads[] = {
    {SarnForwardModel::kName, &ParseSarnPayload},
    {AdaptiveNeuronModel::kName, &ParseNeuronPayload},
};

}  // namespace

bool IsLegacyModelFile(std::string_view text) {
  return text.starts_with(kMagic) && text.substr(kMagic.size()).starts_with(" ");
}

LegModels ParseLegacyModelFile(std::string_view text, std::string_view source) {
  const std::string src(source);
  Lines in(CheckedBody(text, src), src);
  const auto magic = in.Expect(2, kMagic, "'" + std::string(kMagic) + " 1'");
  if (magic[1] != "1")
    in.Fail("text format version " + std::string(magic[1]) + " is not supported");
  const auto kind = in.Expect(2, "kind", "'kind <name>'");
  PayloadParser parse = nullptr;
  for (const auto& [name, parser] : kPayloads) parse = kind[1] == name ? parser : parse;
  if (parse == nullptr) in.Fail("unknown kind '" + std::string(kind[1]) + "'");
  LegModels models;
  for (int l = 0; l < kNumLegs; ++l) {
    const std::string leg(kLegNames[l]);
    const auto head = in.Expect(3, "leg", "'leg " + leg + " <bytes>'");
    if (head[1] != leg) in.Fail("expected 'leg " + leg + " <bytes>'");
    const auto bytes = static_cast<size_t>(in.Integer(head[2], 0, 1LL << 40));
    if (bytes > in.remaining())
      in.Fail("leg " + leg + ": " + std::to_string(bytes) +
              " bytes declared, more than the file holds");
    models[l] = parse(text.substr(in.pos(), bytes), src + " (leg " + leg + ")");
    in.Skip(bytes);
  }
  return models;
}

}  // namespace sarnwalk::forward_model
