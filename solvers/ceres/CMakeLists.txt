# The Ceres backend: bounded nonlinear least squares (Levenberg-Marquardt with
# SuiteSparse/CHOLMOD) plus an augmented-Lagrangian loop for the general
# constraints. Ceres' headers are only included by the .cpp files.
catchopt_add_backend(ceres REGISTER registerCeresBackend
  SOURCES src/ceres_solver.cpp src/ceres_options.cpp
  LIBRARIES Ceres::ceres)
