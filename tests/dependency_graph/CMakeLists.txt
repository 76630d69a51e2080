# The library graph of docs/overview.md against CMake's own (cmake --graphviz on
# this source tree): fails if the committed graph is stale or if an arrow
# between catchopt libraries points upward (scripts/dependency_graph.sh).
add_test(NAME dependency_graph COMMAND ${PROJECT_SOURCE_DIR}/scripts/dependency_graph.sh --check)
set_tests_properties(dependency_graph PROPERTIES TIMEOUT 300)

# The check itself: a hand-made graph in which core links control must be
# refused, naming that arrow (and only that one: solver -> core points down).
add_test(NAME dependency_graph_refuses_an_upward_arrow
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/dependency_graph.sh --check-dot ${CMAKE_CURRENT_SOURCE_DIR}/upward_arrow.dot)
set_tests_properties(dependency_graph_refuses_an_upward_arrow PROPERTIES
  PASS_REGULAR_EXPRESSION "catchopt_core \\(core\\) -> catchopt_control \\(control\\): the arrow points upward"
  FAIL_REGULAR_EXPRESSION "catchopt_solver_ipopt \\(solvers\\) -> catchopt_core")
