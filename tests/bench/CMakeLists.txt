# Google Benchmark programs (not run by ctest): speed is measured here, not in unit tests.
find_package(benchmark REQUIRED)
add_executable(sim_step_bench sim_step_bench.cpp)
target_link_libraries(sim_step_bench PRIVATE balance_sim benchmark::benchmark)
balance_warnings(sim_step_bench)
if(BALANCE_BUILD_UI)
  add_executable(ui_bench ui_bench.cpp)
  target_link_libraries(ui_bench PRIVATE balance_ui benchmark::benchmark)
  balance_warnings(ui_bench)
endif()

find_package(SQLite3 REQUIRED)
add_executable(data_bench data_bench.cpp)
target_link_libraries(data_bench PRIVATE balance_data SQLite::SQLite3 benchmark::benchmark)
balance_warnings(data_bench)

add_executable(session_bench session_bench.cpp)
target_link_libraries(session_bench PRIVATE balance_protocols benchmark::benchmark)
target_compile_definitions(session_bench PRIVATE BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
balance_warnings(session_bench)

add_executable(analysis_bench analysis_bench.cpp)
target_link_libraries(analysis_bench PRIVATE balance_sim benchmark::benchmark)
balance_warnings(analysis_bench)

# Subject identification: speed (Google Benchmark) and the validation table (a plain program).
add_executable(identify_bench identify_bench.cpp)
target_link_libraries(identify_bench PRIVATE balance_sim benchmark::benchmark)
target_include_directories(identify_bench PRIVATE ${PROJECT_SOURCE_DIR})
balance_warnings(identify_bench)
add_executable(identify_validation identify_validation.cpp)
target_link_libraries(identify_validation PRIVATE balance_sim Threads::Threads)
target_include_directories(identify_validation PRIVATE ${PROJECT_SOURCE_DIR})
balance_warnings(identify_validation)

add_executable(figures_bench figures_bench.cpp)
target_link_libraries(figures_bench PRIVATE balance_figures benchmark::benchmark)
balance_warnings(figures_bench)

# The export formats' size, export speed and load time (docs/data.md "Size and speed").
add_executable(export_bench export_bench.cpp)
target_link_libraries(export_bench PRIVATE balance_data)
balance_test_runs_balancelab(export_bench)
balance_warnings(export_bench)

# The psychometric fits' validation table (docs/analysis.md "Psychometric fits"): a plain program.
add_executable(psychometric_validation psychometric_validation.cpp)
target_link_libraries(psychometric_validation PRIVATE balance_sim balance_protocols Threads::Threads)
target_include_directories(psychometric_validation PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(psychometric_validation PRIVATE BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
balance_warnings(psychometric_validation)
