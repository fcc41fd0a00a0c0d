# Tests of data/: the trial store, crash safety, export, replay, merge and check. One
# executable (tests/CMakeLists.txt), one source per line.
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # the HDF5 and MAT exports read back
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
find_package(ZLIB REQUIRED)  # the export's own chunk deflate, inflated back
balance_test(data_test
  SOURCES
    trial_store_test.cpp
    trial_config_json_test.cpp
    crash_safety_test.cpp
    export_test.cpp
    hdf5_export_test.cpp
    shuffle_deflate_test.cpp
    mat_export_test.cpp
    column_table_test.cpp
    replay_test.cpp
    merge_test.cpp
    check_test.cpp
    database_open_test.cpp
    schema_migration_test.cpp
  LIBS
    balance_data
    SQLite::SQLite3
    nlohmann_json::nlohmann_json
    PkgConfig::HDF5
    PkgConfig::MATIO
    ZLIB::ZLIB
)
