#pragma once
// Helpers for the experiment-runner tests: a scratch folder per test and a
// deterministic cell runner whose result is a function of its parameters.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments::testing {

inline std::filesystem::path scratchFolder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() /
                      ("catchopt_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline double numberOf(const Cell& cell, const std::string& name) {
  const ParameterValue* value = cell.find(name);
  return value && std::holds_alternative<double>(*value) ? std::get<double>(*value) : 0.0;
}

/// objective_value = a * 1000 + b; "fail" cells (a divisible by 7) report infeasible.
inline std::string syntheticResult(const Cell& cell, int delay_ms = 0) {
  if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  const double a = numberOf(cell, "a"), b = numberOf(cell, "b");
  const bool fail = std::fmod(a, 7.0) == 0.0;
  char text[160];
  std::snprintf(text, sizeof text, R"({"status":"%s","objective_value":%.17g,"iterations":%d})",
                fail ? "infeasible" : "optimal", a * 1000 + b, static_cast<int>(a));
  return text;
}

inline SweepSpec syntheticSpec(int a_count, int b_count) {
  return parseSweepSpec("sweep:\n  scenario: none.yaml\n  parameters:\n    a: {range: [1, " + std::to_string(a_count) +
                            ", 1]}\n    b: {range: [1, " + std::to_string(b_count) + ", 1]}\n",
                        "/tmp/synthetic.yaml");
}

}  // namespace catchopt::experiments::testing
