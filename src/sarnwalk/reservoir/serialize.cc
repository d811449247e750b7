#include "sarnwalk/reservoir/serialize.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/serial.h"

namespace sarnwalk::reservoir {
namespace {

std::uint64_t Fnv1a(std::string_view s) { return Fnv1a64(s); }
void AppendDouble(std::string& out, double v) { AppendHexDouble(out, v); }

// writes "param <path> <value>" lines from a Visit list.
struct ParamWriter {
  std::string prefix;
  std::string* out;
  void Line(std::string_view name, const std::string& value) {
    *out += "param " + prefix + std::string(name) + " " + value + "\n";
  }
  void operator()(std::string_view name, double& f, const Spec&) {
    std::string v;
    AppendDouble(v, f);
    Line(name, v);
  }
  void operator()(std::string_view name, int& f, const Spec&) { Line(name, std::to_string(f)); }
  void operator()(std::string_view name, std::uint64_t& f, const Spec&) {
    Line(name, std::to_string(f));
  }
  void operator()(std::string_view name, bool& f, const Spec&) { Line(name, f ? "true" : "false"); }
  void operator()(std::string_view name, std::string& f, const Spec&) { Line(name, f); }
  template <class T>
  void Section(std::string_view name, T& sub) {
    ParamWriter w{prefix + std::string(name) + ".", out};
    sub.Visit(w);
  }
};

void AppendMatrix(std::string& out, const char* kind, const std::string& name,
                  const Eigen::MatrixXd& m) {
  out.append(kind).append(" ").append(name).append(" ").append(std::to_string(m.rows()));
  if (std::string_view(kind) == "matrix") out.append(" ").append(std::to_string(m.cols()));
  out.append("\n");
  if (std::string_view(kind) == "vector") {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (i) out += ' ';
      AppendDouble(out, m(i, 0));
    }
    out += "\n";
    return;
  }
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (j) out += ' ';
      AppendDouble(out, m(i, j));
    }
    out += "\n";
  }
}

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  // bytes not yet read
  size_t remaining() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }

  [[noreturn]] void Fail(const std::string& what) const {
    throw UserError(std::string(source_) + ":" + std::to_string(line_no_) + ": " + what);
  }
  bool NextLine(std::vector<std::string_view>& tokens) {
    while (pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_no_;
      tokens = Split(line);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  double Double(std::string_view t) const {
    double v = 0;
    auto res = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::hex);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) {
      Fail("expected a hexadecimal floating-point number, got '" + std::string(t) + "'");
    }
    return v;
  }
  long long Integer(std::string_view t, long long lo, long long hi) const {
    long long v = 0;
    auto res = std::from_chars(t.data(), t.data() + t.size(), v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size() || v < lo || v > hi) {
      Fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "], got '" + std::string(t) + "'");
    }
    return v;
  }
  int line_no() const { return line_no_; }

 private:
  std::string_view text_, source_;
  size_t pos_ = 0;
  int line_no_ = 0;
};

// fills fields from the "param" entries; throws on a missing or malformed entry.
struct ParamReader {
  std::string prefix;
  std::map<std::string, std::pair<std::string, int>>* values;  // path -> (text, line)
  std::string_view source;
  const std::string* Take(std::string_view name, int* line) {
    auto it = values->find(prefix + std::string(name));
    if (it == values->end()) {
      throw UserError(std::string(source) + ": missing param " + prefix + std::string(name));
    }
    *line = it->second.second;
    return &it->second.first;
  }
  [[noreturn]] void Bad(std::string_view name, int line, const std::string& text) {
    throw UserError(std::string(source) + ":" + std::to_string(line) + ": malformed value '" +
                    text + "' for param " + prefix + std::string(name));
  }
  void operator()(std::string_view name, double& f, const Spec&) {
    int line = 0;
    const std::string& t = *Take(name, &line);
    auto res = std::from_chars(t.data(), t.data() + t.size(), f, std::chars_format::hex);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) Bad(name, line, t);
    values->erase(prefix + std::string(name));
  }
  template <class I>
  void ReadInt(std::string_view name, I& f) {
    int line = 0;
    const std::string& t = *Take(name, &line);
    auto res = std::from_chars(t.data(), t.data() + t.size(), f);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) Bad(name, line, t);
    values->erase(prefix + std::string(name));
  }
  void operator()(std::string_view name, int& f, const Spec&) { ReadInt(name, f); }
  void operator()(std::string_view name, std::uint64_t& f, const Spec&) { ReadInt(name, f); }
  void operator()(std::string_view name, bool& f, const Spec&) {
    int line = 0;
    const std::string t = *Take(name, &line);
    if (t != "true" && t != "false") Bad(name, line, t);
    f = t == "true";
    values->erase(prefix + std::string(name));
  }
  void operator()(std::string_view name, std::string& f, const Spec&) {
    int line = 0;
    f = *Take(name, &line);
    values->erase(prefix + std::string(name));
  }
  template <class T>
  void Section(std::string_view name, T& sub) {
    ParamReader r{prefix + std::string(name) + ".", values, source};
    sub.Visit(r);
  }
};

}  // namespace

std::string SerializeSarn(const Sarn& sarn) {
  std::string out = std::string(kSarnMagic) + " " + std::to_string(kSarnFormatVersion) + "\n";
  SarnParams params = sarn.params;
  ParamWriter writer{"", &out};
  params.Visit(writer);
  const Reservoir& res = sarn.reservoir;
  AppendMatrix(out, "matrix", "reservoir.w_in", res.w_in());
  AppendMatrix(out, "matrix", "reservoir.w_rec", res.w_rec());
  AppendMatrix(out, "vector", "reservoir.bias", res.bias());
  AppendMatrix(out, "vector", "reservoir.a", res.a());
  AppendMatrix(out, "vector", "reservoir.b", res.b());
  AppendMatrix(out, "vector", "reservoir.tau", res.tau());
  AppendMatrix(out, "vector", "reservoir.x", res.x());
  AppendMatrix(out, "vector", "reservoir.r", res.r());
  AppendMatrix(out, "matrix", "rls.w_out", sarn.readout.weights());
  AppendMatrix(out, "matrix", "rls.p", sarn.readout.p_matrix());
  out += "count rls.updates " + std::to_string(sarn.readout.updates()) + "\n";
  out += "checksum " + HexU64(Fnv1a(out)) + "\n";
  return out;
}

Sarn DeserializeSarn(std::string_view text, std::string_view source) {
  const std::string src(source);
  // checksum: the last non-empty line covers every byte before it.
  {
    std::string_view body = text;
    while (!body.empty() && (body.back() == '\n' || body.back() == '\r' || body.back() == ' ')) {
      body.remove_suffix(1);
    }
    const size_t nl = body.rfind('\n');
    const std::string_view last = nl == std::string_view::npos ? body : body.substr(nl + 1);
    const auto tokens = Split(last);
    if (tokens.size() != 2 || tokens[0] != "checksum") {
      throw UserError(src + ": not a complete sarnwalk model file (no final checksum line; "
                            "truncated or not a model)");
    }
    const std::string want = HexU64(Fnv1a(text.substr(0, nl + 1)));
    if (tokens[1] != want) {
      throw UserError(src + ": checksum mismatch (file corrupt or edited): expected " + want +
                      ", got " + std::string(tokens[1]));
    }
  }
  Parser p(text, source);
  std::vector<std::string_view> tok;
  if (!p.NextLine(tok) || tok.size() != 2 || tok[0] != kSarnMagic) {
    throw UserError(src + ": not a sarnwalk model file (expected first line '" +
                    std::string(kSarnMagic) + " " + std::to_string(kSarnFormatVersion) + "')");
  }
  const long long version = p.Integer(tok[1], 0, 1 << 30);
  if (version != kSarnFormatVersion) {
    throw UserError(src + ": model format version " + std::to_string(version) +
                    " is not supported (this build reads version " +
                    std::to_string(kSarnFormatVersion) + ")");
  }
  std::map<std::string, std::pair<std::string, int>> values;
  std::map<std::string, Eigen::MatrixXd> blocks;
  long long updates = -1;
  while (p.NextLine(tok)) {
    if (tok[0] == "checksum") break;
    if (tok[0] == "param") {
      if (tok.size() != 3) p.Fail("expected 'param <path> <value>'");
      if (!values.emplace(std::string(tok[1]), std::make_pair(std::string(tok[2]), p.line_no()))
               .second) {
        p.Fail("duplicate param " + std::string(tok[1]));
      }
    } else if (tok[0] == "matrix" || tok[0] == "vector") {
      const bool is_matrix = tok[0] == "matrix";
      if (tok.size() != (is_matrix ? 4u : 3u)) {
        p.Fail(is_matrix ? "expected 'matrix <name> <rows> <cols>'" : "expected 'vector <name> <n>'");
      }
      const std::string name(tok[1]);
      const long long rows = p.Integer(tok[2], 0, 1000000);
      const long long cols = is_matrix ? p.Integer(tok[3], 0, 1000000) : 1;
      // each value takes at least two bytes ("x "): a size the rest of the file cannot hold is
      // refused before its memory is taken
      if (rows * cols > static_cast<long long>(p.remaining() / 2)) {
        p.Fail(name + ": " + std::to_string(rows) + " x " + std::to_string(cols) +
               " values declared, more than the rest of the file holds");
      }
      Eigen::MatrixXd m(rows, cols);
      const long long lines = is_matrix ? rows : 1;
      const long long per_line = is_matrix ? cols : rows;
      for (long long i = 0; i < lines; ++i) {
        std::vector<std::string_view> row;
        if (!p.NextLine(row)) p.Fail("unexpected end of file inside " + name);
        if (static_cast<long long>(row.size()) != per_line) {
          p.Fail(name + ": expected " + std::to_string(per_line) + " values, got " +
                 std::to_string(row.size()));
        }
        for (long long j = 0; j < per_line; ++j) {
          const double v = p.Double(row[j]);
          if (is_matrix) m(i, j) = v; else m(j, 0) = v;
        }
      }
      if (!blocks.emplace(name, std::move(m)).second) p.Fail("duplicate block " + name);
    } else if (tok[0] == "count") {
      if (tok.size() != 3 || tok[1] != "rls.updates") p.Fail("expected 'count rls.updates <n>'");
      updates = p.Integer(tok[2], 0, (1LL << 62));
    } else {
      p.Fail("unknown entry '" + std::string(tok[0]) + "'");
    }
  }
  SarnParams params;
  ParamReader reader{"", &values, source};
  params.Visit(reader);
  if (!values.empty()) {
    throw UserError(src + ":" + std::to_string(values.begin()->second.second) + ": unknown param " +
                    values.begin()->first);
  }
  SarnParams checked = params;
  Validate(checked);
  CheckReservoirParams(params.reservoir, "reservoir.");
  auto take = [&](const char* name) {
    auto it = blocks.find(name);
    if (it == blocks.end()) throw UserError(src + ": missing block " + name);
    Eigen::MatrixXd m = std::move(it->second);
    blocks.erase(it);
    return m;
  };
  ReservoirWeights w;
  w.w_in = take("reservoir.w_in");
  w.w_rec = take("reservoir.w_rec");
  w.bias = take("reservoir.bias");
  w.a = take("reservoir.a");
  w.b = take("reservoir.b");
  w.tau = take("reservoir.tau");
  const Eigen::VectorXd x = take("reservoir.x"), r = take("reservoir.r");
  const Eigen::MatrixXd w_out = take("rls.w_out"), pm = take("rls.p");
  if (!blocks.empty()) throw UserError(src + ": unknown block " + blocks.begin()->first);
  if (updates < 0) throw UserError(src + ": missing 'count rls.updates'");
  Reservoir res(params.reservoir, w);
  const int n = params.reservoir.units;
  if (x.size() != n || r.size() != n || !x.allFinite() || !r.allFinite()) {
    throw UserError(src + ": reservoir.x and reservoir.r must hold " + std::to_string(n) +
                    " finite values each");
  }
  res.SetState(x, r);
  RlsReadout readout(n, params.outputs, params.rls);
  readout.SetState(w_out, pm, updates);
  return Sarn(params, std::move(res), std::move(readout));
}

}  // namespace sarnwalk::reservoir
