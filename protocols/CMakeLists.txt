# balance_protocols: protocol files, schedules, the trial state machine, session runners
# (issue 5). For now the TrialSink interface that data/ implements.
add_library(balance_protocols INTERFACE)
target_include_directories(balance_protocols INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(balance_protocols INTERFACE balance_sim)
