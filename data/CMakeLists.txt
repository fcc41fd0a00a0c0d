# balance_data: the trial database (SQLite) and its exports.
find_package(OpenSSL REQUIRED)
add_library(balance_data STATIC
  digest.cpp
)
target_include_directories(balance_data PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(balance_data PUBLIC balance_sim PRIVATE OpenSSL::Crypto)
balance_warnings(balance_data)
