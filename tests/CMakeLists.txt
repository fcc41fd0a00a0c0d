# GoogleTest suites, mirroring the source tree. Each test file is its own executable so a
# crash in one suite does not hide the others; gtest_discover_tests registers each case.
find_package(GTest REQUIRED)
include(GoogleTest)

# balance_test(<name> SOURCES ... LIBS ...)
function(balance_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  balance_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name}")
endfunction()

add_subdirectory(sim)
add_subdirectory(app)
if(BALANCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(BALANCE_BUILD_UI)
  add_subdirectory(ui)
endif()
