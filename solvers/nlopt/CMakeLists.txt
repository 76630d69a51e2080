# The NLopt backend (SLSQP, AUGLAG, AUGLAG_EQ, MMA, CCSAQ). NLopt's headers
# are only included by the .cpp files.
catchopt_add_backend(nlopt REGISTER registerNloptBackend
  SOURCES src/nlopt_solver.cpp src/nlopt_options.cpp
  LIBRARIES PkgConfig::NLOPT)
