#include "sarnwalk/common/json_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sarnwalk/common/error.h"

namespace sarnwalk {
namespace {

void AppendDouble(std::string& out, double v) {
  if (!std::isfinite(v)) {
    throw UserError("a non-finite number (" + FormatNumber(v) + ") has no JSON form");
  }
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  std::string_view s(buf, res.ptr - buf);  // [-]d[.ddd]e(+|-)XX, the shortest digits
  if (s.front() == '-') {
    out += '-';
    s.remove_prefix(1);
  }
  const size_t e_at = s.find('e');
  std::string digits(1, s[0]);
  if (e_at > 1) digits.append(s.substr(2, e_at - 2));
  int e_abs = 0;  // the exponent's digits after its sign
  std::from_chars(s.data() + e_at + 2, s.data() + s.size(), e_abs);
  const int e = s[e_at + 1] == '-' ? -e_abs : e_abs;
  const int n = static_cast<int>(digits.size());
  if (e < -4 || e > 15) {
    out += digits[0];
    if (n > 1) out.append(".").append(digits, 1);
    char exp[8];
    std::snprintf(exp, sizeof exp, "e%c%02d", e < 0 ? '-' : '+', e_abs);
    out += exp;
  } else if (e < 0) {
    out.append("0.").append(-e - 1, '0').append(digits);
  } else if (e + 1 < n) {
    out.append(digits, 0, e + 1).append(".").append(digits, e + 1);
  } else {
    out.append(digits).append(e + 1 - n, '0').append(".0");
  }
}

void AppendEscape(std::string& out, unsigned code) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\u%04x", code);
  out += buf;
}

// decodes the UTF-8 sequence at s[i] (nlohmann::json::parse has checked it); a byte that starts no
// valid sequence stands for itself.
unsigned NextCodePoint(const std::string& s, size_t& i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = byte(i);
  const int extra = c >= 0xf0 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : 0;
  if (extra == 0 || i + extra >= s.size()) {
    ++i;
    return c;
  }
  unsigned code = c & (0x3f >> extra);
  for (int k = 1; k <= extra; ++k) code = (code << 6) | (byte(i + k) & 0x3f);
  i += extra + 1;
  return code;
}

// a JSON string as Python writes it with ensure_ascii=True.
void AppendString(std::string& out, const std::string& s) {
  out += '"';
  for (size_t i = 0; i < s.size();) {
    const char c = s[i];
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      unsigned code = NextCodePoint(s, i);
      if (code >= 0x10000) {
        code -= 0x10000;
        AppendEscape(out, 0xd800 + (code >> 10));
        AppendEscape(out, 0xdc00 + (code & 0x3ff));
      } else {
        AppendEscape(out, code);
      }
      continue;
    }
    ++i;
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      default:
        if (u < 0x20 || u == 0x7f) {
          AppendEscape(out, u);
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

bool IsContainer(const nlohmann::json& j) { return j.is_array() || j.is_object(); }

void Write(std::string& out, const nlohmann::json& j, bool pretty, int indent);

// the elements of an array or object (keys given by `key`) between its brackets.
template <class Items, class Key>
void WriteItems(std::string& out, const Items& items, bool pretty, int indent, bool broken,
                Key&& key) {
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += pretty && !broken ? ", " : ",";
    first = false;
    if (broken) out.append("\n").append(indent + 2, ' ');
    key(item);
    Write(out, item.value(), pretty, indent + 2);
  }
  if (broken) out.append("\n").append(indent, ' ');
}

void Write(std::string& out, const nlohmann::json& j, bool pretty, int indent) {
  switch (j.type()) {
    case nlohmann::json::value_t::object:
      out += '{';
      WriteItems(out, j.items(), pretty, indent, pretty && !j.empty(), [&](const auto& item) {
        AppendString(out, item.key());
        out += pretty ? ": " : ":";
      });
      out += '}';
      break;
    case nlohmann::json::value_t::array: {
      bool nested = false;
      for (const auto& e : j) nested = nested || IsContainer(e);
      out += '[';
      WriteItems(out, j.items(), pretty, indent, pretty && nested, [](const auto&) {});
      out += ']';
      break;
    }
    case nlohmann::json::value_t::string:
      AppendString(out, j.get_ref<const std::string&>());
      break;
    case nlohmann::json::value_t::boolean:
      out += j.get<bool>() ? "true" : "false";
      break;
    case nlohmann::json::value_t::number_integer:
      out += std::to_string(j.get<std::int64_t>());
      break;
    case nlohmann::json::value_t::number_unsigned:
      out += std::to_string(j.get<std::uint64_t>());
      break;
    case nlohmann::json::value_t::number_float:
      AppendDouble(out, j.get<double>());
      break;
    default:
      out += "null";
      break;  // null (and the parser-internal kinds binary, discarded)
  }
}

}  // namespace

std::string CanonicalJson(const nlohmann::json& j) {
  std::string out;
  Write(out, j, false, 0);
  return out;
}

std::string PrettyJson(const nlohmann::json& j) {
  std::string out;
  Write(out, j, true, 0);
  return out + "\n";
}

std::string PythonFloatText(double v) {
  std::string out;
  AppendDouble(out, v);
  return out;
}

}  // namespace sarnwalk
