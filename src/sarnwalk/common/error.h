#pragma once
// Error tiers (STYLE.md item 6):
//  (a) bad user input (config, command line, files): throw UserError; the CLI prints its message and
//      exits 2 without writing partial output;
//  (b) programmer invariants: assert();
//  (c) numerical trouble at run time: a status with a reason in the result struct (never a silent NaN).
#include <stdexcept>
#include <string>

namespace sarnwalk {

// a bad value from the user: the message says what was expected and what was got.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// formats a double compactly for messages ("0.15", "1e-06").
std::string FormatNumber(double value);
// the shortest text that reads back as exactly `value` ("0.1", "0.16666666666666666"): for text
// that is read again (config files, --show-config).
std::string ExactNumber(double value);

}  // namespace sarnwalk
