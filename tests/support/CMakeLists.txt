# catchopt::test_support: the fixtures shared by the tests and the benchmarks
# (small problems with known optima, the IRB 120 reference problems and
# scenario, synthetic path-parameter data, robot and sweep fixtures, shared
# checks and finite differences, the benchmarks' timing loop), header only,
# included as "catchopt/test_support/<name>.hpp". Not a layer of the
# library graph: it sits above every library it serves.
add_library(catchopt_test_support INTERFACE)
add_library(catchopt::test_support ALIAS catchopt_test_support)
target_include_directories(catchopt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_test_support INTERFACE catchopt::experiments catchopt::problems catchopt::core)

# catchopt::test_allocation_counter: the allocation counter of
# catchopt/test_support/allocation_counter.hpp. An object library, so its
# replaced malloc is linked whether or not anything references it; it replaces
# the allocator of the whole program, so only the programs that count link it.
add_library(catchopt_test_allocation_counter OBJECT src/allocation_counter.cpp)
add_library(catchopt::test_allocation_counter ALIAS catchopt_test_allocation_counter)
target_include_directories(catchopt_test_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
catchopt_target_defaults(catchopt_test_allocation_counter)

# Adds every subfolder of the calling folder that has a CMakeLists.txt (but
# tests/support, added once from the top level): tests/ and benchmarks/ nest
# their folders as the modules do, each folder adding its own subfolders.
function(catchopt_add_subdirectories)
  file(GLOB dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(REMOVE_ITEM dirs ${PROJECT_SOURCE_DIR}/tests/support)
  foreach(dir IN LISTS dirs)
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
