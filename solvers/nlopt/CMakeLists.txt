# The NLopt backend (SLSQP, AUGLAG, AUGLAG_EQ, MMA, CCSAQ). NLopt's headers
# are only included by the .cpp files.
add_library(catchopt_solver_nlopt src/nlopt_solver.cpp src/nlopt_options.cpp)
add_library(catchopt::solver_nlopt ALIAS catchopt_solver_nlopt)
target_include_directories(catchopt_solver_nlopt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_solver_nlopt PUBLIC catchopt::solver_base PRIVATE PkgConfig::NLOPT)
catchopt_target_defaults(catchopt_solver_nlopt)
catchopt_register_backend(nlopt registerNloptBackend)
