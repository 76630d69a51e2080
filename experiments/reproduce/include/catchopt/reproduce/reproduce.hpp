#pragma once
// `catchopt reproduce`: every finding of the report (X. Fu, "Saving Energy
// Catching A Ball", 2018) that the toolkit can re-create, run on our model
// and written to OUT/REPORT.md beside the report's own claim, with a verdict
// decided from the numbers by a stated rule and links to the tables, plots,
// databases and experiment files behind each figure.
//
// Each finding runs in isolation: an exception inside one is recorded as
// that finding's failure and the others still run and are written.

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "catchopt/core/enum_text.hpp"

namespace catchopt::reproduce {

struct ReproduceOptions {
  /// Fewer cells and runs per finding (each finding says which), so the
  /// whole run takes a minute or two on a 2-core machine. Default: the full run.
  bool quick = false;
  /// Folder of REPORT.md and everything it links. Created if missing; the
  /// folders of the findings inside it are replaced on every run.
  std::string out_dir = "results/report";
  /// Worker processes for the sweeps and closed-loop runs; 0 = one per core.
  int jobs = 0;
  /// Progress lines (one per finding, and the sweeps' own); nullptr = silent.
  std::ostream* progress = nullptr;
  /// The source tree whose experiments/ holds the experiment files; empty =
  /// the tree this library was built from.
  std::string source_dir;
  /// Run only these findings (by id, see findingIds()); empty = all.
  std::vector<std::string> only;
  /// Solve the report's problem (experiments::reportProblemOverrides():
  /// torque limits at midpoints only, no speed limits, no viscous friction
  /// in the optimizer, no rotor inertia) instead of the physically faithful
  /// defaults the experiment files leave in place. Default: the defaults.
  bool report_problem = false;
  /// A previous run's folder (its findings.json): each finding's verdict and
  /// figures from that run are written beside this run's. Empty: none.
  std::string beside_dir;

  bool IsValid(std::string* error) const;
};

enum class Verdict {
  kAgree,   ///< our figures support the report's claim
  kPartly,  ///< part of the claim holds on our model
  kDiffer,  ///< our figures contradict it
  kFailed,  ///< the finding could not be computed (see Finding::failure)
};
/// Names in REPORT.md (enum_text.hpp: toString, parseEnum).
constexpr std::array<EnumName<Verdict>, 4> enumNames(Verdict) {
  return {{{Verdict::kAgree, "agree"}, {Verdict::kPartly, "partly"},
           {Verdict::kDiffer, "differ"}, {Verdict::kFailed, "failed"}}};
}

/// A file a finding wrote or used, as a path relative to REPORT.md.
struct Link {
  std::string label;
  std::string path;
};

struct Finding {
  std::string id;     ///< e.g. "time_vs_energy"; also its folder in out_dir
  std::string title;  ///< section heading
  std::string report_claim;  ///< the report's claim, with its numbers
  std::string ours;          ///< our figures, one line
  Verdict verdict = Verdict::kFailed;
  std::string rule;          ///< how the verdict follows from the numbers
  std::string explanation;   ///< why we agree or differ
  std::string quick_note;    ///< what --quick left out ("" for a full run)
  /// Markdown blocks (tables, paragraphs) for the finding's section.
  std::vector<std::string> details;
  std::vector<Link> outputs;      ///< tables, plots, data, databases written
  std::vector<Link> experiments;  ///< experiment files used
  std::string failure;            ///< the reason, when verdict is kFailed
  double wall_s = 0.0;            ///< time the finding (or its group's shared runs) took
  bool shared_runs = false;       ///< wall_s covers runs shared with other findings
};

struct ReproduceSummary {
  std::vector<Finding> findings;
  std::string report_path;  ///< OUT/REPORT.md
  int failed = 0;           ///< findings with Verdict::kFailed
  double wall_s = 0.0;
};

/// The ids of every finding, in report order.
std::vector<std::string> findingIds();

/// Runs the findings and writes OUT/REPORT.md. Throws InputError for invalid
/// options or an out_dir that cannot be created or written; a finding that
/// fails is recorded in the summary and the report, not thrown.
ReproduceSummary runReproduce(const ReproduceOptions& options);

}  // namespace catchopt::reproduce
