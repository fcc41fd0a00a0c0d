# lab/ tests: the real-time loop's pieces with scripted clocks; the loop itself, the window's
# one trial and the commands that open windows under their own Xvfb (tests/ui/xvfb_server.h,
# fixtures in tests/ui/fixtures.h and tests/ui/window_fixtures.h); the off-screen frames.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(X11 REQUIRED)
set(x11_screen ${PROJECT_SOURCE_DIR}/tests/ui/x11_screen.cpp)

balance_test(lab_realtime_test SOURCES realtime_test.cpp LIBS balance_lab)
balance_test(lab_window_test SOURCES window_test.cpp ${x11_screen}
             LIBS balance_lab X11::X11 X11::Xtst)
balance_test(lab_session_loop_test SOURCES session_loop_test.cpp ${x11_screen}
             LIBS balance_lab balance_data nlohmann_json::nlohmann_json X11::X11 X11::Xtst)

# The commands, run as a user runs them (the balancelab binary).
foreach(t window_cli run_window_cli render_cli render_db)
  balance_test(lab_${t}_test SOURCES ${t}_test.cpp
               LIBS balance_ui balance_data nlohmann_json::nlohmann_json)
  target_compile_definitions(lab_${t}_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>"
                             BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(lab_${t}_test balancelab)
endforeach()

if(BALANCE_SANITIZE)
  foreach(t lab_realtime_test lab_window_test lab_session_loop_test lab_window_cli_test
            lab_run_window_cli_test lab_render_cli_test lab_render_db_test)
    target_link_libraries(${t} PRIVATE balance_lsan_suppressions)
  endforeach()
endif()
