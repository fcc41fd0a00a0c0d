find_package(SQLite3 REQUIRED)
balance_test(data_trial_store_test SOURCES trial_store_test.cpp LIBS balance_data SQLite::SQLite3)
balance_test(data_trial_config_json_test SOURCES trial_config_json_test.cpp LIBS balance_data)
find_package(nlohmann_json 3.11 REQUIRED)
balance_test(data_crash_safety_test SOURCES crash_safety_test.cpp
             LIBS balance_data SQLite::SQLite3 nlohmann_json::nlohmann_json)
balance_test(data_export_test SOURCES export_test.cpp
             LIBS balance_data SQLite::SQLite3 nlohmann_json::nlohmann_json)
balance_test(data_replay_test SOURCES replay_test.cpp LIBS balance_data SQLite::SQLite3)
balance_test(data_merge_test SOURCES merge_test.cpp LIBS balance_data SQLite::SQLite3)
balance_test(data_database_open_test SOURCES database_open_test.cpp
             LIBS balance_data SQLite::SQLite3)
balance_test(data_check_test SOURCES check_test.cpp LIBS balance_data SQLite::SQLite3)
