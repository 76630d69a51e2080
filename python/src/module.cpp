// _catchopt: the compiled part of the Python package catchopt
// (python/catchopt/__init__.py re-exports it; docs/python.md). Bad input
// (InputError, ModelError) becomes ValueError with the message the command
// line prints.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt::python {

std::mutex& serialBackendMutex() {
  static std::mutex mutex;
  return mutex;
}

bool needsSerialBackend(const std::string& backend) { return backend == "ipopt"; }

std::unique_lock<std::mutex> lockBackend(const std::string& backend) {
  if (!needsSerialBackend(backend)) return {};
  return std::unique_lock<std::mutex>(serialBackendMutex());
}

}  // namespace catchopt::python

PYBIND11_MODULE(_catchopt, module) {
  namespace cp = catchopt::python;
  module.doc() = "catchopt: time- and energy-optimal motion along a path (docs/python.md)";
  pybind11::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const catchopt::InputError& input_error) {
      PyErr_SetString(PyExc_ValueError, input_error.what());
    }
  });
  cp::bindRobot(module);
  cp::bindPaths(module);
  cp::bindScenario(module);
  cp::bindSolve(module);
  cp::bindSimulate(module);
}
