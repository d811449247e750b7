#pragma once
// Error tiers (docs/style.md, "Errors"):
//  (a) bad user input (config, command line, files): throw UserError; the CLI prints its
//      message and exits 2 without writing partial output;
//  (b) programmer invariants: assert();
//  (c) numerical trouble at run time: a status with a reason in the result struct (never a
//      silent NaN).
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
// formats a double exactly: the shortest text that reads back to the same double ("0.15",
// "0.4782608695652174"), for values that are read back (config dumps, parameter values).
std::string FormatExact(double value);

}  // namespace sarnwalk
