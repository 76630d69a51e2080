# The ipm backend: a sparse primal-dual interior-point method written for
# the small, very sparse path-parameter problems of the online loop, where
# Ipopt's per-iteration cost (MUMPS) exceeds the 4 ms sample time. The KKT
# system is factorized by Eigen's SimplicialLDLT (see docs/backends.md).
add_library(catchopt_solver_ipm src/ipm_algorithm.cpp src/ipm_barrier.cpp src/ipm_kkt.cpp src/ipm_options.cpp src/ipm_restoration.cpp src/ipm_session.cpp src/ipm_solver.cpp)
add_library(catchopt::solver_ipm ALIAS catchopt_solver_ipm)
target_include_directories(catchopt_solver_ipm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_solver_ipm PUBLIC catchopt::solver_base PRIVATE Eigen3::Eigen)
catchopt_target_defaults(catchopt_solver_ipm)
catchopt_register_backend(ipm registerIpmBackend)
