# Own targets call catchopt_target_defaults(); third-party headers are
# included as SYSTEM so that their warnings do not count against our code.
add_library(catchopt_warnings INTERFACE)
target_compile_options(catchopt_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CATCHOPT_WERROR)
  target_compile_options(catchopt_warnings INTERFACE -Werror)
endif()

if(CATCHOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen switches to its hand-made aligned allocator when it sees
  # __SANITIZE_ADDRESS__, but Debian's static libceres.a was compiled without
  # sanitizers and so with the system allocator: the Eigen templates both
  # instantiate (e.g. the AMD ordering of SimplicialLDLT) would then allocate
  # one way and free the other, depending on which copy the linker keeps.
  # glibc's and ASan's malloc both return 16-byte aligned blocks, so every
  # translation unit of a program uses the system allocator, as Ceres does.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

if(CATCHOPT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CATCHOPT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Every library instrumented for coverage and sanitized; the fuzz targets
  # add -fsanitize=fuzzer (libFuzzer's main) themselves (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

function(catchopt_target_defaults target)
  target_link_libraries(${target} PRIVATE catchopt_warnings)
endfunction()
