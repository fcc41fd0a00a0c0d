cmake_minimum_required(VERSION 3.25)
project(balancelab VERSION 0.1.0 LANGUAGES C CXX)

# balancelab: human balancing experiments on a screen (see README.md).
# Layout and dependency rules: sim/ links Eigen only; image/ (the one PNG writer) links
# libpng only; data/, protocols/, figures/ (cairo charts, on sim/ and image/) and ui/ (on
# sim/, protocols/ and image/) build on them; lab/ (the real-time loop) on ui/, protocols/ and
# data/; app/ is the command line over them. BALANCE_BUILD_UI=OFF builds and tests everything
# but ui/ and lab/ with no SDL/GL installed.

option(BALANCE_BUILD_UI "Build ui/ and the windowed application (needs SDL2, OSMesa, ImGui)" ON)
option(BALANCE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BALANCE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(BALANCE_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(BALANCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/warnings.cmake)
include(cmake/ccache.cmake)
include(cmake/sanitize.cmake)
include(cmake/unity.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# The git revision is recorded in every session's provenance.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE BALANCE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT BALANCE_GIT_REVISION)
  set(BALANCE_GIT_REVISION "unknown")
endif()

add_subdirectory(sim)
add_subdirectory(image)
add_subdirectory(data)
add_subdirectory(protocols)
add_subdirectory(figures)
if(BALANCE_BUILD_UI)
  add_subdirectory(ui)
  add_subdirectory(lab)
endif()
add_subdirectory(app)
include(cmake/install.cmake)  # cmake --install, the Debian package, man pages (issue 16)

if(BALANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
