#pragma once
// What the two studies beyond the report share (path choice against energy,
// reproduce_path_energy.cpp; sensitivity of the energy-optimal catch,
// reproduce_sensitivity.cpp): reading the flow-map values their experiment
// files sweep, and the README.md each writes into its folder, which
// scripts/make_study_results.sh copies to results/NAME.

#include <string>
#include <vector>

#include "findings.hpp"

namespace catchopt::reproduce {

/// The value of `key:` in a one-line YAML flow map as a sweep value writes it
/// ("{kind: cubic, tangent_factors: [1, 1]}" -> key tangent_factors gives
/// "[1, 1]"); "" when the key is not there.
std::string flowMapField(const std::string& text, const std::string& key);

/// A throw's label from a `ball` sweep value: "report's ball" for the one
/// given by position and velocity, "seed K" for a random one.
std::string throwLabel(const std::string& ball);

/// A CSV field: quoted when it holds a comma or a quote.
std::string csvField(const std::string& text);

/// Writes folder/README.md: the finding's title, how the folder was made
/// (command and experiment files, linked as from results/NAME), our figures,
/// the verdict and its rule, the explanation, the tables and the files.
void writeStudyReadme(const Context& context, const Finding& f, const fs::path& folder, const std::string& what,
                      const std::vector<std::string>& experiment_files, const std::vector<std::string>& files);

}  // namespace catchopt::reproduce
