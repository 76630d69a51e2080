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
endif()

function(catchopt_target_defaults target)
  target_link_libraries(${target} PRIVATE catchopt_warnings)
endfunction()
