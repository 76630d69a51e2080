#pragma once
// The identity of a sweep cell: a SHA-256 over everything its result depends
// on, so a stored result is reused only for exactly the same inputs.
//
//   key = SHA-256( "catchopt-cell/" kResultFormatVersion "\n" inputs )
//
// where inputs is canonical JSON (keys sorted, no whitespace, numbers at
// full precision) of the cell's fully resolved scenario: the scenario
// document after the cell's overrides (its comments, formatting and key
// order gone; the sweep and description sections left out, so growing a
// sweep or rewording it keeps every old cell), the values its readers
// resolved (defaults filled, torque limits after their rule, the path's
// points after any CSV was read, the robot's description) and the SHA-256
// of the bytes of every file it reads (the URDF). The source revision and
// build type are recorded beside each result, never hashed: a rebuild does
// not invalidate stored results, a changed result format does
// (kResultFormatVersion).

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments {

/// Bumped whenever the stored result object changes meaning or shape.
inline constexpr const char* kResultFormatVersion = "2";

/// Lower-case hex SHA-256 of bytes (OpenSSL libcrypto).
std::string sha256Hex(std::string_view bytes);

/// The cell key of already-canonical inputs (the formula above).
std::string cellKeyOf(const std::string& canonical_inputs);

/// A robot's identity: its name, the SHA-256 of its URDF's bytes, its
/// holding torque limits, armature, tool link and workspace sphere.
nlohmann::json robotIdentityJson(const RobotDescription& robot);

/// The resolved values of a scenario as JSON (see the header comment).
nlohmann::json resolvedScenarioJson(const Scenario& scenario);

/// The canonical inputs of one cell of a scenario sweep: the override-applied
/// document, the resolved scenario and the digests of its files. Throws
/// InputError like cellScenario.
std::string scenarioCellInputs(const std::string& base_text, const SweepSpec& spec, const Cell& cell);

/// The canonical inputs of a cell that is only its parameters (sweeps whose
/// cells are not scenarios, e.g. reproduce's job lists).
std::string parameterCellInputs(const Cell& cell);

}  // namespace catchopt::experiments
