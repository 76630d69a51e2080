#pragma once
// A catch study: seeded throws (core/ball/throw_generator.hpp) through the
// whole online chain of a closed-loop configuration (catch_simulation.hpp):
// noisy camera, ball estimator, moving catch point, shrinking-horizon loop,
// delayed drives, mismatched plant.
//
// Throw i of a study is the i-th draw of ThrowGenerator(distribution, seed);
// each is classified (control/catchability.hpp) before any loop runs, and
// only catchable throws are run, so a rate counts the controller's catches
// among throws that can be caught at all. Every run gets its own plant: link
// masses, link inertias and both friction coefficients scaled by factors
// drawn uniformly in [1 - mismatch, 1 + mismatch] (seeded by the study seed
// and the throw's index), on top of the configuration's own scales, and its
// own measurement and camera noise seeds.
//
// A miss is put down to one cause, in this order:
//   inverse_kinematics the loop never solved, and some estimate's catch point
//                      had no inverse-kinematics solution;
//   estimate_too_late  the loop never solved (no plan before the ball came);
//   infeasible         most solves of the run failed (fallbacks);
//   arrival_speed      the tool was within the catch radius, but too fast;
//   termination        the termination operation ran and ended off the ball;
//   tracking           otherwise: the arm did not follow the plan.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/control/catchability.hpp"
#include "catchopt/core/ball/throw_generator.hpp"
#include "catchopt/experiments/catch_statistics.hpp"

namespace catchopt::experiments {

struct CatchStudySettings {
  int throws = 100;  ///< throws drawn, >= 1
  std::uint64_t seed = 1;
  ThrowDistribution distribution;
  /// Half-width of the plant's seeded scale factors, in [0, 0.5).
  double mismatch = 0.10;
  CatchabilityOptions catchability;

  bool IsValid(std::string* error) const;
};

struct CatchStudyRecord {
  int index = 0;           ///< draw index, 0-based
  Throw ball;
  ModelScaling plant;      ///< the run's plant scales
  Catchability catchability;
  bool ran = false;        ///< the loop ran (catchable throws only)
  ClosedLoopSummary summary;
  std::map<std::string, int> fallbacks;  ///< failed solves by status
  std::string miss_cause;  ///< "" when caught or not run
  long steps = 0;          ///< controller steps of the run
};

struct CatchStudyResult {
  std::vector<CatchStudyRecord> records;
  int catchable = 0, caught = 0;
  ProportionInterval rate;                 ///< caught among catchable, Wilson 95 %
  std::map<std::string, int> stages;       ///< throws by catchability stage
  std::map<std::string, int> miss_causes;
  std::map<std::string, int> fallbacks;    ///< failed solves by status over all runs
  /// Failed solves by cause over all runs (ClosedLoopSummary::failure_causes),
  /// and the runs with at least one failed solve by the cause of their first.
  std::map<std::string, int> failure_causes, first_failure_causes;
  /// CPU time per controller step over every step of every run [ms].
  double median_step_cpu_ms = 0.0, p999_step_cpu_ms = 0.0, max_step_cpu_ms = 0.0;
  long steps = 0, steps_over_sample_time = 0;
};

/// Throw index of a study: the index-th draw (0-based) of
/// ThrowGenerator(settings.distribution, settings.seed).
Throw studyThrow(const CatchStudySettings& settings, int index);

/// One throw of a study (index, ball as studyThrow gives it): its own plant
/// and noise, classified, and run through the loop when catchable. Appends
/// the CPU time of each step to step_cpu when given. The same record
/// runCatchStudy makes for that throw.
CatchStudyRecord runCatchStudyThrow(const CatchSimulationConfig& base, const CatchStudySettings& settings, int index,
                                    const Throw& ball, std::vector<double>* step_cpu = nullptr);

/// The cause of a missed catch, by the order above.
std::string catchMissCause(const ClosedLoopSummary& summary, double catch_radius);

/// Runs the study on base (its ball is replaced throw by throw). progress,
/// if given, is called after every throw. Throws InputError on invalid
/// settings or a base configuration the study cannot vary (a first path
/// other than the loop's chord cubic).
CatchStudyResult runCatchStudy(const CatchSimulationConfig& base, const CatchStudySettings& settings,
                               const std::function<void(const CatchStudyRecord&)>& progress = {});

/// The per-throw table (CSV, one row per draw; the last columns: the failed
/// solves by cause and the time, s and cause of the first, empty without
/// one) and the summary (JSON).
void writeCatchStudyCsv(const CatchStudyResult& result, std::ostream& out);
std::string catchStudySummaryJson(const CatchStudyResult& result, const CatchStudySettings& settings,
                                  const CatchSimulationConfig& base, int indent = 2);

}  // namespace catchopt::experiments
