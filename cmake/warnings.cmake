# Per-target warnings: balance_warnings(target) adds the project's warning set.
function(balance_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # GCC 12 (Debian 12's 12.2) reports -Wrestrict inside libstdc++'s std::string when
  # `"literal" + std::string` is inlined at -O2/-O3 (GCC bugs 105329 and 105651): a
  # memcpy "accessing 9223372036854775810 or more bytes". A false positive in the library's
  # code, not ours; in this tree it arose in app/cli_util.cpp, app/size_option.cpp,
  # lab/one_trial_protocol.cpp, protocols/trial_keys.cpp, protocols/trial_keys_markdown.cpp
  # and two test/benchmark files of the Release build. Silenced for that compiler only.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(BALANCE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
