# catchopt::solvers: the Solver base class and one folder per backend. Each
# backend is its own library (catchopt::solver_<name>) so that it links only
# its own third-party solver; catchopt::solvers bundles them with a registry.
# Depends on problems (and core); knows no robot and reads no files.
add_library(catchopt_solver_base src/solver.cpp src/option_text.cpp)
add_library(catchopt::solver_base ALIAS catchopt_solver_base)
target_include_directories(catchopt_solver_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_solver_base PUBLIC catchopt::problems)
catchopt_target_defaults(catchopt_solver_base)

set(CATCHOPT_BACKENDS ipopt nlopt ceres reachability ipm)
set(CATCHOPT_BACKEND_TARGETS "")
foreach(backend IN LISTS CATCHOPT_BACKENDS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${backend}/CMakeLists.txt)
    add_subdirectory(${backend})
    list(APPEND CATCHOPT_BACKEND_TARGETS catchopt::solver_${backend})
  endif()
endforeach()

add_library(catchopt_solvers src/registry.cpp)
add_library(catchopt::solvers ALIAS catchopt_solvers)
target_link_libraries(catchopt_solvers PUBLIC catchopt::solver_base PRIVATE ${CATCHOPT_BACKEND_TARGETS})
foreach(backend IN LISTS CATCHOPT_BACKENDS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${backend}/CMakeLists.txt)
    string(TOUPPER ${backend} BACKEND_UPPER)
    target_compile_definitions(catchopt_solvers PRIVATE CATCHOPT_WITH_${BACKEND_UPPER})
  endif()
endforeach()
catchopt_target_defaults(catchopt_solvers)
