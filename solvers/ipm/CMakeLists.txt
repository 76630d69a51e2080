# The ipm backend: a sparse primal-dual interior-point method written for
# the small, very sparse path-parameter problems of the online loop, where
# Ipopt's per-iteration cost (MUMPS) exceeds the 4 ms sample time. The KKT
# system is factorized by Eigen's SimplicialLDLT (see docs/backends.md).
catchopt_add_backend(ipm REGISTER registerIpmBackend
  SOURCES src/ipm_algorithm.cpp src/ipm_barrier.cpp src/ipm_kkt.cpp src/ipm_options.cpp src/ipm_restoration.cpp src/ipm_session.cpp src/ipm_solver.cpp
  LIBRARIES Eigen3::Eigen)
