#pragma once
// The objective of a path-parameter problem: a parameter of the problem
// (makePathParameterProblem), not of the data, so one PathParameterData
// serves the time-, energy- and time-energy-optimal problems alike.
//   T = sum_i dt_i,   E = sum_i sum_j (tau_ij / tau_max_j)^2 dt_i
// (path_parameter_data.hpp; Verscheure et al. 2009).

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "catchopt/core/enum_text.hpp"

namespace catchopt {

enum class PathObjective {
  kTime,        ///< min T
  kEnergy,      ///< min E
  kTimeEnergy,  ///< min T + gamma E (Verscheure et al. 2009)
};

/// The names of PathObjective in files and flags (enum_text.hpp: toString, parseEnum).
constexpr std::array<EnumName<PathObjective>, 3> enumNames(PathObjective) {
  return {{
      {PathObjective::kTime, "time"},
      {PathObjective::kEnergy, "energy"},
      {PathObjective::kTimeEnergy, "time-energy"},
  }};
}
/// Inverse of toString; nullopt for an unknown name.
inline std::optional<PathObjective> pathObjectiveFromString(std::string_view name) {
  return parseEnum<PathObjective>(name);
}

struct PathObjectiveSpec {
  PathObjective kind = PathObjective::kTime;
  /// Weight of E in PathObjective::kTimeEnergy, finite and >= 0
  /// (dimensionless: E is in s); not read by the other kinds.
  double gamma = 1.0;

  /// The weights (alpha, beta) of f = alpha T + beta E.
  double timeWeight() const { return kind == PathObjective::kEnergy ? 0.0 : 1.0; }
  double energyWeight() const {
    return kind == PathObjective::kTime ? 0.0 : (kind == PathObjective::kEnergy ? 1.0 : gamma);
  }
  /// f from T and E (the verifier's objective).
  double value(double duration, double energy) const;

  bool IsValid(std::string* error) const;
};

}  // namespace catchopt
