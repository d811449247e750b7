#pragma once
// Small pieces shared by the project's hashes and saved files (the model cache key, sweep records,
// forward-model files): the FNV-1a 64-bit hash and its hexadecimal text.
//
//   h = 0xcbf29ce484222325; for each byte c: h = (h XOR c) * 0x100000001b3 (mod 2^64)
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

}  // namespace sarnwalk
