# balance_lab: the one real-time loop over protocols::Session (lab/session_loop.h), its
# pieces (frame pacing, physics scheduling, frame statistics, input latency), the subject's
# overlay and the console's view model, and the off-screen frames of a trial as the subject
# saw it (lab/frame_renderer.h). Built with BALANCE_BUILD_UI only.
find_package(nlohmann_json 3.11 REQUIRED)

add_library(balance_lab STATIC
  console_view.cpp
  frame_renderer.cpp
  frame_sink.cpp
  identify_worker.cpp
  one_trial_protocol.cpp
  reaction_view.cpp
  session_loop.cpp
  subject_overlay.cpp
  target_zone.cpp
  window_setup.cpp
  realtime/clock.cpp
  realtime/frame_pacer.cpp
  realtime/frame_stats.cpp
  realtime/input_latency.cpp
  realtime/step_scheduler.cpp
)
target_include_directories(balance_lab PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(balance_lab PUBLIC balance_ui balance_protocols balance_data
                      PRIVATE nlohmann_json::nlohmann_json)
balance_warnings(balance_lab)
