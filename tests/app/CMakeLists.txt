# Tests of the balancelab command line: most run the real binary (run_command.h), as a user
# meets it. One executable (tests/CMakeLists.txt), one source per line.
find_package(nlohmann_json 3.11 REQUIRED)
# pandas comes from Debian's python3 (python3-pandas), which a python3 earlier on PATH (pyenv,
# venv) may lack: prefer /usr/bin.
find_program(BALANCE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(BALANCE_PYTHON3 python3)
# The readers of the exports (tests/app/export_readers_test.cpp; scripts/deps.sh installs them):
# a test whose reader is missing skips with the package to install.
find_program(BALANCE_OCTAVE octave-cli)
find_program(BALANCE_RSCRIPT Rscript)
find_program(BALANCE_FFPROBE ffprobe)
balance_test(app_test
  SOURCES
    simulate_cli_test.cpp
    export_cli_test.cpp
    export_readers_test.cpp
    export_formats_cli_test.cpp
    plot_cli_test.cpp
    progress_line_test.cpp
    replay_cli_test.cpp
    check_cli_test.cpp
    run_cli_test.cpp
    analyze_cli_test.cpp
    shard_cli_test.cpp
    slurm_cli_test.cpp
    reliability_cli_test.cpp
    identify_cli_test.cpp
    subject_cli_test.cpp
    reaction_cli_test.cpp
    report_cli_test.cpp
    html_report_test.cpp
  LIBS
    balance_app
    balance_data
    nlohmann_json::nlohmann_json
)
target_compile_definitions(app_test PRIVATE
  BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BALANCE_PYTHON3="${BALANCE_PYTHON3}"
  BALANCE_OCTAVE="$<$<BOOL:${BALANCE_OCTAVE}>:${BALANCE_OCTAVE}>"
  BALANCE_RSCRIPT="$<$<BOOL:${BALANCE_RSCRIPT}>:${BALANCE_RSCRIPT}>"
  BALANCE_FFPROBE="$<$<BOOL:${BALANCE_FFPROBE}>:${BALANCE_FFPROBE}>"
  PANDAS_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/pandas_load.py")
balance_test_runs_balancelab(app_test)
