# GoogleTest suites, mirroring the source tree. Each test file is its own executable so a
# crash in one suite does not hide the others; gtest_discover_tests registers each case.
find_package(GTest REQUIRED)
include(GoogleTest)

# balance_test(<name> SOURCES ... LIBS ... [TIMEOUT seconds] [COST seconds])
# TIMEOUT overrides ctest's --timeout for this suite's cases (a case that is slow only under
# the sanitizers, with the reason stated where it is used). COST: about how long a case runs;
# `ctest -j` starts the costliest first, so on a clean clone (no timing history) a long case
# runs beside the many short ones instead of after them.
function(balance_test name)
  cmake_parse_arguments(T "" "TIMEOUT;COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  balance_warnings(${name})
  set(props LABELS "${name}")
  if(T_TIMEOUT)
    list(APPEND props TIMEOUT ${T_TIMEOUT})
  endif()
  if(T_COST)
    list(APPEND props COST ${T_COST})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

add_subdirectory(sim)
add_subdirectory(protocols)
add_subdirectory(app)
add_subdirectory(data)
add_subdirectory(install)
if(BALANCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(BALANCE_BUILD_UI)
  add_subdirectory(ui)
endif()

# The manual: every relative link of README.md, docs/ and protocols/README.md resolves
# (tests/docs/check_links.py), and the checker itself finds a broken file and anchor.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.links COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/check_links.py
                                 ${PROJECT_SOURCE_DIR})
add_test(NAME docs.links_self_test COMMAND Python3::Interpreter
                                           ${PROJECT_SOURCE_DIR}/tests/docs/check_links.py --self-test)
set_tests_properties(docs.links docs.links_self_test PROPERTIES LABELS docs)
