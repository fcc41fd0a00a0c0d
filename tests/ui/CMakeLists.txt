# ui/ tests. Off-screen ones use OSMesa; windowed ones start their own Xvfb (xvfb_server.h),
# one per test process (ctest runs each case as its own process). The set-up screen
# (balancelab with no subcommand) is tested in-process, through XTest and on the CLI. One
# executable (tests/CMakeLists.txt), one source per line.
find_package(X11 REQUIRED)
balance_test(ui_test
  SOURCES
    scene_test.cpp
    tessellate_test.cpp
    follow_camera_test.cpp
    latency_check_test.cpp
    golden_test.cpp
    delay_test.cpp
    input_test.cpp
    gamepad_test.cpp
    launcher_test.cpp
    launcher_cli_test.cpp
    x11_screen.cpp
  LIBS
    balance_app
    balance_ui
    X11::X11
    X11::Xtst
)
target_compile_definitions(ui_test PRIVATE BALANCE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
balance_test_runs_balancelab(ui_test WINDOWS)
