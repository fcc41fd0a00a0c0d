# Tests of protocols/: staircases, counterbalancing, schedules, validation (with a randomized
# fuzz test), the trial state machine and sessions with an in-memory sink, and the staircase
# on the model subject against the theory. BALANCE_SOURCE_DIR lets tests read the bundled
# protocols and protocols/README.md.
find_package(nlohmann_json 3.11 REQUIRED)
set(protocol_test_defs BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

balance_test(protocols_logic_test SOURCES staircase_test.cpp latin_square_test.cpp
             trial_machine_test.cpp script_input_test.cpp LIBS balance_protocols)
balance_test(protocols_parser_test SOURCES parser_test.cpp library_test.cpp library_model_test.cpp
             LIBS balance_protocols)
target_compile_definitions(protocols_parser_test PRIVATE ${protocol_test_defs})
balance_test(protocols_fuzz_test SOURCES parser_fuzz_test.cpp LIBS balance_protocols)
target_compile_definitions(protocols_fuzz_test PRIVATE ${protocol_test_defs})
balance_test(protocols_schedule_test SOURCES schedule_test.cpp
             LIBS balance_protocols nlohmann_json::nlohmann_json)
balance_test(protocols_session_test SOURCES session_test.cpp
             LIBS balance_protocols nlohmann_json::nlohmann_json)
balance_test(protocols_convergence_test SOURCES staircase_convergence_test.cpp LIBS balance_protocols)
target_compile_definitions(protocols_convergence_test PRIVATE ${protocol_test_defs})
balance_test(protocols_session_db_test SOURCES session_db_test.cpp LIBS balance_protocols balance_data)
