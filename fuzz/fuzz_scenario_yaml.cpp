// The scenario reader on arbitrary YAML: parseScenario either returns a
// scenario or throws InputError; nothing else may escape. The file's robot
// names resolve against the shipped robots.
#include <cstddef>
#include <cstdint>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const catchopt::experiments::Scenario scenario = catchopt::experiments::parseScenario(text, "fuzz.yaml", ".");
    (void)scenario;
  } catch (const catchopt::InputError&) {
  }
  return 0;
}
