#include "catchopt/problems/path_objective.hpp"

#include <cmath>

namespace catchopt {

double PathObjectiveSpec::value(double duration, double energy) const {
  switch (kind) {
    case PathObjective::kTime:
      return duration;
    case PathObjective::kEnergy:
      return energy;
    case PathObjective::kTimeEnergy:
      return duration + gamma * energy;
  }
  return duration;
}

bool PathObjectiveSpec::IsValid(std::string* error) const {
  if (!(std::isfinite(gamma) && gamma >= 0.0)) {
    if (error != nullptr) *error = "gamma must be a finite number >= 0";
    return false;
  }
  return true;
}

}  // namespace catchopt
