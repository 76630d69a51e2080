# The Ipopt backend (interior point, exact sparse Hessian, MUMPS). Ipopt's
# headers are only included by the .cpp files.
add_library(catchopt_solver_ipopt src/ipopt_solver.cpp src/ipopt_options.cpp src/ipopt_adapter.cpp)
add_library(catchopt::solver_ipopt ALIAS catchopt_solver_ipopt)
target_include_directories(catchopt_solver_ipopt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_solver_ipopt PUBLIC catchopt::solver_base PRIVATE PkgConfig::IPOPT)
catchopt_target_defaults(catchopt_solver_ipopt)
catchopt_register_backend(ipopt registerIpoptBackend)
