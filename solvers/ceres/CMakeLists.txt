# The Ceres backend: bounded nonlinear least squares (Levenberg-Marquardt with
# SuiteSparse/CHOLMOD) plus an augmented-Lagrangian loop for the general
# constraints. Ceres' headers are only included by the .cpp files.
add_library(catchopt_solver_ceres src/ceres_solver.cpp src/ceres_options.cpp)
add_library(catchopt::solver_ceres ALIAS catchopt_solver_ceres)
target_include_directories(catchopt_solver_ceres PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_solver_ceres PUBLIC catchopt::solver_base PRIVATE Ceres::ceres)
catchopt_target_defaults(catchopt_solver_ceres)
catchopt_register_backend(ceres registerCeresBackend)
