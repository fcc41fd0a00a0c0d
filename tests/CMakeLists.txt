# GoogleTest suites, mirroring the source tree: one executable per folder (fewer sanitizer
# builds and links, docs/development.md "How fast the tests are"). gtest_discover_tests
# registers every case as its own ctest test, run in its own process, so a crash in one case
# hides no other.
find_package(GTest REQUIRED)
include(GoogleTest)

# balance_test(<name> SOURCES ... LIBS ... [SLOW <gtest filter>] [SLOW_TIMEOUT seconds])
# SLOW names the cases (a gtest filter, `:`-separated) that belong to the slow suite: they
# carry the label `slow`, which ./scripts/test.sh leaves out and .ci/run runs
# (`ctest -L slow`); SLOW_TIMEOUT overrides ctest's --timeout for them, and they are marked
# costly so that `ctest -j` starts them first, beside the many short ones.
function(balance_test name)
  cmake_parse_arguments(T "" "SLOW;SLOW_TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  balance_warnings(${name})
  balance_unity(${name})
  if(NOT T_SLOW)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
    return()
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${T_SLOW}"
                       PROPERTIES LABELS ${name})
  set(slow_props LABELS slow COST 1000)
  if(T_SLOW_TIMEOUT)
    list(APPEND slow_props TIMEOUT ${T_SLOW_TIMEOUT})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${T_SLOW}"
                       PROPERTIES ${slow_props})
endfunction()

# balance_test_runs_balancelab(<name> [WINDOWS]): the program runs the balancelab binary
# (BALANCELAB_BIN, built before it). WINDOWS: it also opens GL windows itself, whose drivers'
# allocations at exit LeakSanitizer is told to ignore (ui/lsan_suppressions.cpp).
function(balance_test_runs_balancelab name)
  cmake_parse_arguments(R "WINDOWS" "" "" ${ARGN})
  target_compile_definitions(${name} PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
  add_dependencies(${name} balancelab)
  if(R_WINDOWS AND BALANCE_SANITIZE)
    target_link_libraries(${name} PRIVATE balance_lsan_suppressions)
  endif()
endfunction()

add_subdirectory(sim)
add_subdirectory(image)
add_subdirectory(figures)
add_subdirectory(protocols)
add_subdirectory(app)
add_subdirectory(data)
add_subdirectory(install)
if(BALANCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(BALANCE_BUILD_UI)
  add_subdirectory(ui)
  add_subdirectory(lab)
endif()

# The manual: every relative link of README.md, docs/ and protocols/README.md resolves
# (tests/docs/check_links.py), and the checker itself finds a broken file and anchor.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.links COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/check_links.py
                                 ${PROJECT_SOURCE_DIR})
add_test(NAME docs.links_self_test COMMAND Python3::Interpreter
                                           ${PROJECT_SOURCE_DIR}/tests/docs/check_links.py --self-test)
set_tests_properties(docs.links docs.links_self_test PROPERTIES LABELS docs)
