# balance_data: the trial database (SQLite): schema, writer thread, reader, export, merge,
# replay. Implements protocols::TrialSink.
find_package(OpenSSL REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
# The single-file exports: HDF5 (Debian's libhdf5-dev, serial) and MATLAB v7 (libmatio-dev).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# zlib: the HDF5 export deflates its sample chunks itself, on a second core (shuffle_deflate.h).
find_package(ZLIB REQUIRED)

# data/schema.sql is compiled in as a string (re-run CMake when it changes).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql BALANCE_SCHEMA_SQL)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/schema_identifications.sql BALANCE_IDENTIFICATIONS_SQL)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/schema_reaction.sql BALANCE_REACTION_SQL)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS schema.sql
             schema_identifications.sql schema_reaction.sql)
configure_file(schema_sql.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/data/schema_sql.h @ONLY)

add_library(balance_data STATIC
  atomic_file.cpp
  check.cpp
  column_table.cpp
  database.cpp
  database_create.cpp
  health_check.cpp
  identifications.cpp
  digest.cpp
  export.cpp
  export_tables.cpp
  hdf5_export.cpp
  mat_export.cpp
  merge.cpp
  reaction_trials.cpp
  recovery.cpp
  replay.cpp
  sample_columns.cpp
  shuffle_deflate.cpp
  sqlite_db.cpp
  sqlite_sink.cpp
  store_writer.cpp
  table_writer.cpp
  trial_config_json.cpp
  trial_reader.cpp
  trial_row.cpp
  trial_store.cpp
  writer_lock.cpp
)
target_include_directories(balance_data PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(balance_data PUBLIC balance_sim balance_protocols Threads::Threads
                      PRIVATE OpenSSL::Crypto SQLite::SQLite3 nlohmann_json::nlohmann_json
                              PkgConfig::HDF5 PkgConfig::MATIO ZLIB::ZLIB)
balance_warnings(balance_data)
