find_package(nlohmann_json 3.11 REQUIRED)
balance_test(app_simulate_cli_test SOURCES simulate_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_simulate_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
add_dependencies(app_simulate_cli_test balancelab)
