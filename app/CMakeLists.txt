# The balancelab executable: thin wiring of sim/, data/, protocols/ (and ui/).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PNG REQUIRED)

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)

# Everything but main(), so tests can drive the subcommands in-process.
add_library(balance_app STATIC
  catalog.cpp
  cli_util.cpp
  cmd_check.cpp
  cmd_export.cpp
  cmd_replay.cpp
  cmd_run.cpp
  cmd_simulate.cpp
  session_provenance.cpp
  trial_options.cpp
  analysis_options.cpp
  canvas.cpp
  chart_png.cpp
  cmd_analyze.cpp
  cmd_analyze_chart.cpp
  cmd_analyze_critical.cpp
  cmd_analyze_dcurves.cpp
  cmd_analyze_design.cpp
  cmd_analyze_roots.cpp
  cmd_analyze_stabilizability.cpp
  cmd_analyze_sweep.cpp
)
target_include_directories(balance_app PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(balance_app PUBLIC balance_sim balance_data balance_protocols CLI11::CLI11
                      nlohmann_json::nlohmann_json PNG::PNG)
balance_warnings(balance_app)

add_executable(balancelab main.cpp)
target_link_libraries(balancelab PRIVATE balance_app)
balance_warnings(balancelab)
