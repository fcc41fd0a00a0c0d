# ui/ tests. Off-screen ones use OSMesa; windowed ones start their own Xvfb (xvfb_server.h).
balance_test(ui_scene_test SOURCES scene_test.cpp tessellate_test.cpp latency_check_test.cpp
             follow_camera_test.cpp
             LIBS balance_ui)
balance_test(ui_golden_test SOURCES golden_test.cpp LIBS balance_ui)
target_compile_definitions(ui_golden_test PRIVATE
  BALANCE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
balance_test(ui_delay_test SOURCES delay_test.cpp LIBS balance_ui)
find_package(nlohmann_json 3.11 REQUIRED)
balance_test(ui_render_cli_test SOURCES render_cli_test.cpp LIBS balance_ui nlohmann_json::nlohmann_json)
target_compile_definitions(ui_render_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
add_dependencies(ui_render_cli_test balancelab)
balance_test(ui_render_db_test SOURCES render_db_test.cpp LIBS balance_ui nlohmann_json::nlohmann_json)
target_compile_definitions(ui_render_db_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                           BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ui_render_db_test balancelab)
# Issue 19: every frame of every trial of model sessions of the stick protocols shows the
# stick (render --db); the _slow_ one runs more seeds (ctest -L slow).
foreach(t ui_stick_in_view_test ui_stick_in_view_slow_test)
  balance_test(${t} SOURCES stick_in_view_test.cpp LIBS balance_ui nlohmann_json::nlohmann_json)
  target_compile_definitions(${t} PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                             BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${t} balancelab)
endforeach()
target_compile_definitions(ui_stick_in_view_slow_test PRIVATE BALANCE_STICK_IN_VIEW_SLOW)
balance_test(ui_run_window_cli_test SOURCES run_window_cli_test.cpp
             LIBS balance_ui balance_data nlohmann_json::nlohmann_json)
target_compile_definitions(ui_run_window_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                           BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ui_run_window_cli_test balancelab)
balance_test(ui_window_cli_test SOURCES window_cli_test.cpp LIBS balance_ui)
target_compile_definitions(ui_window_cli_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
add_dependencies(ui_window_cli_test balancelab)
balance_test(ui_input_test SOURCES input_test.cpp gamepad_test.cpp LIBS balance_ui)
find_package(X11 REQUIRED)
balance_test(ui_window_test SOURCES window_app_test.cpp x11_screen.cpp LIBS balance_app X11::X11 X11::Xtst)
balance_test(ui_session_window_test SOURCES session_window_test.cpp x11_screen.cpp
             LIBS balance_app X11::X11 X11::Xtst)
# The set-up screen (balancelab with no subcommand): in-process, XTest, and the CLI.
balance_test(ui_launcher_test SOURCES launcher_test.cpp launcher_cli_test.cpp x11_screen.cpp
             LIBS balance_app X11::X11 X11::Xtst)
target_compile_definitions(ui_launcher_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
add_dependencies(ui_launcher_test balancelab)

if(BALANCE_SANITIZE)
  foreach(t ui_scene_test ui_golden_test ui_delay_test ui_render_cli_test ui_render_db_test
            ui_stick_in_view_test ui_stick_in_view_slow_test
            ui_window_cli_test ui_run_window_cli_test
            ui_input_test ui_window_test ui_session_window_test ui_launcher_test)
    target_link_libraries(${t} PRIVATE balance_lsan_suppressions)
  endforeach()
endif()
