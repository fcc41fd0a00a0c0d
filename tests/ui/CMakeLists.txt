# ui/ tests. Off-screen ones use OSMesa; windowed ones start their own Xvfb (xvfb_server.h).
balance_test(ui_scene_test SOURCES scene_test.cpp tessellate_test.cpp latency_check_test.cpp
             LIBS balance_ui)
balance_test(ui_golden_test SOURCES golden_test.cpp LIBS balance_ui)
target_compile_definitions(ui_golden_test PRIVATE
  BALANCE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
balance_test(ui_delay_test SOURCES delay_test.cpp LIBS balance_ui)
balance_test(ui_input_test SOURCES input_test.cpp gamepad_test.cpp LIBS balance_ui)
find_package(X11 REQUIRED)
# The set-up screen (balancelab with no subcommand): in-process, XTest, and the CLI.
balance_test(ui_launcher_test SOURCES launcher_test.cpp launcher_cli_test.cpp x11_screen.cpp
             LIBS balance_app X11::X11 X11::Xtst)
target_compile_definitions(ui_launcher_test PRIVATE BALANCELAB_BIN="$<TARGET_FILE:balancelab>")
add_dependencies(ui_launcher_test balancelab)

if(BALANCE_SANITIZE)
  foreach(t ui_scene_test ui_golden_test ui_delay_test ui_input_test ui_launcher_test)
    target_link_libraries(${t} PRIVATE balance_lsan_suppressions)
  endforeach()
endif()
