# lab/ tests: the real-time loop's pieces with scripted clocks; the loop itself, the window's
# one trial and the commands that open windows under their own Xvfb (tests/ui/xvfb_server.h,
# fixtures in tests/ui/fixtures.h and tests/ui/window_fixtures.h); the off-screen frames.
# One executable (tests/CMakeLists.txt), one source per line.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(X11 REQUIRED)
balance_test(lab_test
  SOURCES
    realtime_test.cpp
    window_test.cpp
    session_loop_test.cpp
    window_cli_test.cpp
    run_window_cli_test.cpp
    render_cli_test.cpp
    render_db_test.cpp
    stick_in_view_test.cpp
    identify_worker_test.cpp
    render_video_test.cpp
    report_rate_window_test.cpp
    reaction_window_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/ui/x11_screen.cpp
  LIBS
    balance_lab
    balance_data
    nlohmann_json::nlohmann_json
    X11::X11
    X11::Xtst
  # Issue 19: more seeds of every stick protocol rendered frame by frame.
  SLOW MoreSeeds/StickInView.*
)
target_compile_definitions(lab_test PRIVATE BALANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
balance_test_runs_balancelab(lab_test WINDOWS)
