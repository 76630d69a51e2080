# The conic backend: a primal-dual interior-point method for the second-order
# cone programs of the conic view (problems/conic_program.hpp), homogeneous
# self-dual embedding with Nesterov-Todd scaling and Mehrotra
# predictor-corrector; the reduced KKT system is banded in the stage order
# and factorized in O(N) by our own banded Cholesky (docs/backends.md says
# why no Debian library serves).
catchopt_add_backend(conic REGISTER registerConicBackend
  SOURCES src/conic_algorithm.cpp src/conic_cones.cpp src/conic_kkt.cpp src/conic_options.cpp src/conic_solver.cpp
  LIBRARIES Eigen3::Eigen)
