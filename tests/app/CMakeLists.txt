find_package(nlohmann_json 3.11 REQUIRED)
balance_test(app_simulate_cli_test SOURCES simulate_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_simulate_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
add_dependencies(app_simulate_cli_test balancelab)
# balancelab run and check (issue 5): every bundled protocol runs headless in CI.
balance_test(app_check_cli_test SOURCES check_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_check_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                           BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_check_cli_test balancelab)
balance_test(app_run_cli_test SOURCES run_cli_test.cpp LIBS balance_data nlohmann_json::nlohmann_json)
target_compile_definitions(app_run_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                           BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_run_cli_test balancelab)
