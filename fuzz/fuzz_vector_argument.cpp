// The CLI's vector arguments (--q 0,0.5,...): parseVectorArgument either
// returns finite numbers of the expected count or throws InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "catchopt/core/error.hpp"
#include "vector_arguments.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const int expected : {-1, 6}) {
    try {
      const Eigen::VectorXd values = catchopt::cli::parseVectorArgument(text, "--q", expected);
      if (!values.allFinite() || (expected >= 0 && values.size() != expected)) std::abort();
    } catch (const catchopt::InputError&) {
    }
  }
  return 0;
}
