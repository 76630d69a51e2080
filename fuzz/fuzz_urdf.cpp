// The URDF loader on arbitrary text: parseUrdf either returns a model or
// throws ModelError (an InputError); nothing else may escape.
#include <cstddef>
#include <cstdint>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const catchopt::Model model = catchopt::parseUrdf(text, "fuzz.urdf");
    (void)model;
  } catch (const catchopt::InputError&) {
  }
  return 0;
}
