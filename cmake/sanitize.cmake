# BALANCE_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every target (the test
# build of scripts/test.sh). Every UB report is an error (-fno-sanitize-recover).
#
# The sanitizer build compiles with -O1 -g1 in place of the build type's -O2 -g: line tables
# only (the sanitizers' stack traces keep file:line) and less optimisation. Measured on this
# machine on an Eigen-heavy test file, that takes 44 % less compile time (-g1 alone: 21 %), and
# compiling is most of the test command's time (docs/development.md "How fast the tests are").
# A debugger session wants a build of its own (-DCMAKE_BUILD_TYPE=Debug without sanitizers),
# or -DBALANCE_SANITIZE_FLAGS="-O2 -g".
if(NOT BALANCE_SANITIZE)
  return()
endif()
set(BALANCE_SANITIZE_FLAGS "-O1 -g1" CACHE STRING
    "Optimisation and debug information of the sanitizer build (after the build type's)")
separate_arguments(balance_sanitize_flags UNIX_COMMAND "${BALANCE_SANITIZE_FLAGS}")
add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                    -fno-sanitize-recover=undefined ${balance_sanitize_flags})
add_link_options(-fsanitize=address,undefined)
