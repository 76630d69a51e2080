#include "catchopt/problems/path_parameter_data.hpp"

namespace catchopt {

std::string_view toString(PathObjective objective) {
  switch (objective) {
    case PathObjective::kTime:
      return "time";
    case PathObjective::kEnergy:
      return "energy";
    case PathObjective::kTimeEnergy:
      return "time-energy";
  }
  return "unknown";
}

std::optional<PathObjective> pathObjectiveFromString(std::string_view name) {
  if (name == "time") return PathObjective::kTime;
  if (name == "energy") return PathObjective::kEnergy;
  if (name == "time-energy") return PathObjective::kTimeEnergy;
  return std::nullopt;
}

}  // namespace catchopt
