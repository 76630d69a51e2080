#pragma once
// The pieces of the Python module _catchopt (module.cpp), one file per part
// of the API (docs/python.md). Arrays cross as float64 numpy arrays and are
// always copies: nothing returned aliases memory the toolkit keeps.

#include <pybind11/pybind11.h>

#include <mutex>
#include <string>

namespace catchopt::python {

namespace py = pybind11;

void bindRobot(py::module_& module);      ///< Robot (bind_robot.cpp)
void bindPaths(py::module_& module);      ///< Path and its kinds (bind_paths.cpp)
void bindScenario(py::module_& module);   ///< Scenario, solvers(), solver_options() (bind_scenario.cpp)
void bindSolve(py::module_& module);      ///< solve(), Result, feasibility() (bind_solve.cpp)
void bindSimulate(py::module_& module);   ///< simulate() (bind_simulate.cpp)

/// Held while a backend that is not thread-safe runs. Debian's Ipopt 3.11
/// calls MUMPS, which keeps global state: two Ipopt solves at once in one
/// process corrupt each other. Every other backend runs concurrently.
std::mutex& serialBackendMutex();
/// True for the backends that must hold serialBackendMutex() ("ipopt").
bool needsSerialBackend(const std::string& backend);

/// A lock on serialBackendMutex() when backend needs it, else none.
std::unique_lock<std::mutex> lockBackend(const std::string& backend);

}  // namespace catchopt::python
