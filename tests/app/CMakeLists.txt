find_package(nlohmann_json 3.11 REQUIRED)
balance_test(app_simulate_cli_test SOURCES simulate_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_simulate_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
add_dependencies(app_simulate_cli_test balancelab)

# The database commands (issue 4). pandas comes from Debian's python3 (python3-pandas), which
# a python3 earlier on PATH (pyenv, venv) may lack: prefer /usr/bin.
find_program(BALANCE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(BALANCE_PYTHON3 python3)
foreach(t export_cli replay_cli)
  balance_test(app_${t}_test SOURCES ${t}_test.cpp LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(app_${t}_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                             BALANCE_PYTHON3="${BALANCE_PYTHON3}"
                             PANDAS_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/pandas_load.py")
  add_dependencies(app_${t}_test balancelab)
endforeach()

# balancelab run and check (issue 5): every bundled protocol runs headless in CI.
balance_test(app_check_cli_test SOURCES check_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_check_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                           BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_check_cli_test balancelab)
balance_test(app_run_cli_test SOURCES run_cli_test.cpp LIBS balance_data nlohmann_json::nlohmann_json)
target_compile_definitions(app_run_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                           BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_run_cli_test balancelab)

balance_test(app_analyze_cli_test SOURCES analyze_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_analyze_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
add_dependencies(app_analyze_cli_test balancelab)
