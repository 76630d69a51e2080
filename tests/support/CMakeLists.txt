# catchopt::test_support: the fixtures shared by the tests and the benchmarks
# (small problems with known optima, the IRB 120 reference problems and
# scenario, synthetic path-parameter data, robot and sweep fixtures), header
# only, included as "catchopt/test_support/<name>.hpp". Not a layer of the
# library graph: it sits above every library it serves.
add_library(catchopt_test_support INTERFACE)
add_library(catchopt::test_support ALIAS catchopt_test_support)
target_include_directories(catchopt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_test_support INTERFACE catchopt::experiments catchopt::problems catchopt::core)
