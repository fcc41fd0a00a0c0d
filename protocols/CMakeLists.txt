# balance_protocols: protocol files (TOML) -> validated protocol -> trial schedule; adaptive
# staircases; the trial state machine and the session driver shared by the GUI and the
# headless runner (issue 5). Talks to the database only through protocols/trial_sink.h.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_library(balance_protocols STATIC
  diagnostics.cpp
  headless_runner.cpp
  latin_square.cpp
  protocol_parser.cpp
  protocol_reader.cpp
  schedule.cpp
  script_input.cpp
  reaction.cpp
  session.cpp
  staircase.cpp
  text_file.cpp
  toml_json.cpp
  trial_criteria.cpp
  trial_key_table.cpp
  trial_keys.cpp
  trial_keys_markdown.cpp
  trial_machine.cpp
  trial_spec.cpp
)
target_include_directories(balance_protocols PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(balance_protocols PUBLIC balance_sim
                      PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
balance_warnings(balance_protocols)
