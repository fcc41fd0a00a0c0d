# Google Benchmark programs (not run by ctest): speed is measured here, not in unit tests.
find_package(benchmark REQUIRED)
add_executable(sim_step_bench sim_step_bench.cpp)
target_link_libraries(sim_step_bench PRIVATE balance_sim benchmark::benchmark)
balance_warnings(sim_step_bench)
add_executable(analysis_bench analysis_bench.cpp)
target_link_libraries(analysis_bench PRIVATE balance_sim benchmark::benchmark)
balance_warnings(analysis_bench)
