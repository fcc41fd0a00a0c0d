# Tests of protocols/: staircases, counterbalancing, schedules, validation (with a randomized
# fuzz test), the trial state machine and sessions with an in-memory sink, and the staircase
# on the model subject against the theory. BALANCE_SOURCE_DIR lets tests read the bundled
# protocols and protocols/README.md. One executable (tests/CMakeLists.txt), one source per line.
find_package(nlohmann_json 3.11 REQUIRED)
balance_test(protocols_test
  SOURCES
    staircase_test.cpp
    latin_square_test.cpp
    trial_machine_test.cpp
    script_input_test.cpp
    parser_test.cpp
    library_test.cpp
    library_model_test.cpp
    parser_fuzz_test.cpp
    schedule_test.cpp
    session_test.cpp
    staircase_convergence_test.cpp
    session_db_test.cpp
    reaction_test.cpp
  LIBS
    balance_protocols
    balance_data
    nlohmann_json::nlohmann_json
)
target_compile_definitions(protocols_test PRIVATE BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
