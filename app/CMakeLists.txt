# The balancelab executable: the command line over sim/, data/, protocols/ (and lab/, ui/).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)

# Everything but main(), so tests can drive the subcommands in-process.
add_library(balance_app STATIC
  catalog.cpp
  cli_util.cpp
  cmd_check.cpp
  cmd_export.cpp
  cmd_plot.cpp
  cmd_report.cpp
  html_report.cpp
  cmd_replay.cpp
  cmd_run.cpp
  cmd_simulate.cpp
  paper_claims.cpp
  progress_line.cpp
  size_option.cpp
  stop_signals.cpp
  session_provenance.cpp
  trial_options.cpp
  analysis_options.cpp
  figure_options.cpp
  cmd_analyze.cpp
  cmd_analyze_chart.cpp
  shard_parts.cpp
  cmd_analyze_critical.cpp
  cmd_analyze_dcurves.cpp
  cmd_analyze_design.cpp
  cmd_analyze_identify.cpp
  identify_record.cpp
  identify_samples.cpp
  subject_trials.cpp
  subject_rt.cpp
  subject_fit.cpp
  cmd_analyze_subject.cpp
  cmd_analyze_roots.cpp
  cmd_analyze_stabilizability.cpp
  cmd_analyze_sweep.cpp
  windowed_run.cpp
)
# Where the bundled files are: beside the executable once installed; the source tree's only for
# a program inside this build tree (app/resource_paths.h, rule 3). Its own library, so the set-up
# screen and its test link it alone.
add_library(balance_resource_paths STATIC resource_paths.cpp)
target_include_directories(balance_resource_paths PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(balance_resource_paths PRIVATE BALANCE_BUILD_TREE="${PROJECT_BINARY_DIR}"
                           BALANCE_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
balance_warnings(balance_resource_paths)
target_include_directories(balance_app PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(balance_app PUBLIC balance_sim balance_data balance_protocols balance_figures
                      CLI11::CLI11 nlohmann_json::nlohmann_json balance_resource_paths)
balance_warnings(balance_app)
balance_unity(balance_app)
# The GUI commands (render, window, run --window, the set-up screen) need lab/ and ui/.
if(BALANCE_BUILD_UI)
  target_sources(balance_app PRIVATE cmd_render.cpp cmd_run_window.cpp cmd_window.cpp launcher.cpp
                                     launcher_state.cpp window_options.cpp)
  target_link_libraries(balance_app PUBLIC balance_lab balance_ui)
  target_compile_definitions(balance_app PUBLIC BALANCE_HAVE_UI=1)
endif()

add_executable(balancelab main.cpp)
target_link_libraries(balancelab PRIVATE balance_app)
if(BALANCE_BUILD_UI AND BALANCE_SANITIZE)
  target_link_libraries(balancelab PRIVATE balance_lsan_suppressions)
endif()
balance_warnings(balancelab)
