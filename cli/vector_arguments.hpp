#pragma once
// Comma-separated numeric vectors on the command line ("--q 0,0.5,-1,0,0,0").

#include <Eigen/Core>
#include <string>

namespace catchopt::cli {

/// Parses "v1,v2,...,vn" (spaces around values allowed). option names the
/// flag in error messages; expected_size < 0 accepts any non-zero length.
/// Throws InputError (one line) on an empty list, a value that is not a
/// number, a NaN or infinite value, or a wrong count.
Eigen::VectorXd parseVectorArgument(const std::string& text, const std::string& option, int expected_size = -1);

}  // namespace catchopt::cli
