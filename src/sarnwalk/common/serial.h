#pragma once
// Small pieces shared by the project's versioned text formats (saved reservoirs, saved forward
// models): an FNV-1a 64-bit checksum and exact hexadecimal floating-point text (std::to_chars hex),
// so a saved double reads back to the same bits.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace sarnwalk {

// FNV-1a, 64 bit, of the bytes of s.
inline std::uint64_t Fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// 16 lowercase hex digits.
inline std::string HexU64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// appends v as a hexadecimal float ("0x1.8p+1" style, without the 0x).
inline void AppendHexDouble(std::string& out, double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::hex);
  out.append(buf, res.ptr);
}

// parses a whole token written by AppendHexDouble; false if it is not one.
inline bool ParseHexDouble(std::string_view t, double& v) {
  auto res = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::hex);
  return res.ec == std::errc() && res.ptr == t.data() + t.size();
}

}  // namespace sarnwalk
