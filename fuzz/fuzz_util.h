#pragma once
// Shared pieces of the libFuzzer targets (fuzz/*_fuzz.cc, README "Fuzzing"). Each target feeds its
// input to one parser of user input; a UserError is the parser's answer to bad input (a message,
// exit code 2) and is expected. Anything else is a bug: another exception is reported here and
// aborts, and a crash, a hang or a sanitizer report (address, undefined) is caught by libFuzzer
// itself.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "sarnwalk/common/error.h"

namespace sarnwalk::fuzz {

// prints what went wrong (and the text it was about, if any) and aborts: libFuzzer saves the input.
[[noreturn]] inline void Fail(std::string_view what, std::string_view detail = "") {
  std::fprintf(stderr, "\nFUZZ FAILURE: %.*s\n", static_cast<int>(what.size()), what.data());
  if (!detail.empty()) {
    std::fprintf(stderr, "---\n%.*s\n---\n", static_cast<int>(detail.size()), detail.data());
  }
  std::abort();
}

// runs f; true if it returned, false if it threw UserError; aborts on any other exception.
template <class F>
bool Accepts(F&& f) {
  try {
    f();
    return true;
  } catch (const UserError&) {
    return false;
  } catch (const std::exception& e) {
    Fail(std::string("an exception other than UserError: ") + e.what());
  } catch (...) {
    Fail("a non-standard exception");
  }
}

// the input as text.
inline std::string_view Text(const unsigned char* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace sarnwalk::fuzz
