#pragma once
// The README.md of a study's folder (results/pareto, results/calibration):
// the finding's claim, figures, verdict, explanation and tables, written
// beside the files it names, as the folder is committed under results/.
#include <string>

#include "reproduce_support.hpp"

namespace catchopt::reproduce {

/// Writes folder/README.md for finding f of the study `name` (its file
/// experiments/studies/NAME.yaml); links are relative to the folder, and
/// to the source tree as seen from results/NAME/.
void writeStudyReadme(const Context& context, const fs::path& folder, const Finding& f, const std::string& name,
                      const std::string& spec_relative);

}  // namespace catchopt::reproduce
