// The sweep reader on arbitrary YAML: parseSweepSpec either returns a
// specification (its cell count computed without overflow and capped) or
// throws InputError; nothing else may escape.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const catchopt::experiments::SweepSpec spec = catchopt::experiments::parseSweepSpec(text, "fuzz.yaml");
    // The reader caps the count; a spec past the cap would be a finding.
    if (spec.cellCount() < 0 || spec.cellCount() > 10'000'000) std::abort();
  } catch (const catchopt::InputError&) {
  }
  return 0;
}
