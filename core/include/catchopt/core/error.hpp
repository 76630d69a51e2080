#pragma once
// Error types shared by every module.
//
// A user's bad input (a file, a flag, a configuration value) is reported by
// throwing InputError with a single-line message; the command-line program
// prints it on stderr and exits non-zero. Solver failures are never thrown:
// they are results with a status (see problems/solve_result.hpp).

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace catchopt {

/// Bad input from outside the program. what() is one line, fit to print.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A robot description that cannot be loaded (malformed or unsupported URDF).
/// The message names the file and the offending element.
class ModelError : public InputError {
 public:
  using InputError::InputError;
};

/// The failing end of an IsValid(std::string* error): writes message to
/// *error when error is given and returns false.
inline bool failValidation(std::string* error, std::string_view message) {
  if (error != nullptr) *error = message;
  return false;
}

/// The usual range tests of IsValid: finite and > 0, finite and >= 0.
inline bool isFinitePositive(double value) { return std::isfinite(value) && value > 0.0; }
inline bool isFiniteNonNegative(double value) { return std::isfinite(value) && value >= 0.0; }

}  // namespace catchopt
