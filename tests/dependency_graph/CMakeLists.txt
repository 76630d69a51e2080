# The library graph of docs/overview.md against CMake's own (cmake --graphviz on
# this source tree): fails if the committed graph is stale or if an arrow
# between catchopt libraries points upward (scripts/dependency_graph.sh).
add_test(NAME dependency_graph COMMAND ${PROJECT_SOURCE_DIR}/scripts/dependency_graph.sh --check)
set_tests_properties(dependency_graph PROPERTIES TIMEOUT 300)
