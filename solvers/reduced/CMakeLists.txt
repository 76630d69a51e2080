# The reduced backend: the convex path-parameter problems solved in the space
# of b alone (T and E as functions of b, a_i substituted), by a primal-dual
# interior-point method whose Newton matrix is tridiagonal, plus one
# border for T_catch (O(N) per iteration). The rows are the constraint
# kinds' canonical interval rows, pruned as the conic view prunes them; an
# iteration that does not end optimal hands the problem to the conic backend
# for its status and certificate (hence catchopt::solver_conic).
catchopt_add_backend(reduced REGISTER registerReducedBackend
  SOURCES src/reduced_terms.cpp src/reduced_reader.cpp src/reduced_algorithm.cpp src/reduced_iteration.cpp src/reduced_options.cpp src/reduced_solver.cpp
  LIBRARIES Eigen3::Eigen catchopt::solver_conic)
