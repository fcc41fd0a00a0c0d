# Per-target warnings: balance_warnings(target) adds the project's warning set.
function(balance_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(BALANCE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
