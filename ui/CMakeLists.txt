# balance_ui: the two-stage renderer (draw list, GL 3.3 core renderer), its surfaces
# (OSMesa, SDL2 window), PNG files, input devices and the ImGui console panels (issue 6).
# Dependencies per TOOLCHAIN.md: SDL2, OSMesa, Dear ImGui 1.86 (Debian's static archive,
# with our own build of its OpenGL3 backend); PNG files through image/ (the one writer).
find_package(SDL2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# libimgui.a needs SDL's symbols after it (Debian links --as-needed).
target_link_libraries(PkgConfig::IMGUI INTERFACE SDL2::SDL2 ${CMAKE_DL_LIBS})

add_library(balance_ui STATIC
  console.cpp
  imgui_layer.cpp
  draw_list.cpp
  follow_camera.cpp
  font_atlas.cpp
  latency_check.cpp
  osmesa_surface.cpp
  png_queue.cpp
  scene.cpp
  sdl_window.cpp
  setup_screen.cpp
  tessellate.cpp
  view.cpp
  gl/gl_api.cpp
  input/axis_calibration.cpp
  input/event_clock.cpp
  input/event_pump.cpp
  input/gamepad_input.cpp
  input/input_device.cpp
  input/input_timeline.cpp
  input/joystick_poller.cpp
  input/joystick_stamps.cpp
  input/keyboard_input.cpp
  input/mouse_input.cpp
  gl/gl_renderer.cpp
  panels/device_panel.cpp
  panels/frame_timing_panel.cpp
  panels/live_plot_panel.cpp
  panels/live_series.cpp
  panels/session_panel.cpp
  panels/setup_panel.cpp
  panels/stability_chart_panel.cpp
  panels/trial_control_panel.cpp
  scenes/plant_scenes.cpp
  scenes/reaction_wheel_scene.cpp
  scenes/see_saw_scene.cpp
  scenes/stick_cart_scene.cpp
)
target_include_directories(balance_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(balance_ui PUBLIC balance_sim balance_protocols balance_image
                      PkgConfig::IMGUI SDL2::SDL2 Threads::Threads
                      PRIVATE PkgConfig::OSMESA)
balance_warnings(balance_ui)

# ImGui's OpenGL3 backend, our build of it (third-party code: not held to our warning set).
add_library(balance_imgui_gl3 STATIC third_party/imgui_opengl3_backend.cpp)
target_include_directories(balance_imgui_gl3 PRIVATE ${PROJECT_SOURCE_DIR} ${IMGUI_INCLUDEDIR}
                           ${IMGUI_INCLUDEDIR}/backends
                           ${CMAKE_CURRENT_SOURCE_DIR}/third_party)
target_link_libraries(balance_imgui_gl3 PUBLIC PkgConfig::IMGUI ${CMAKE_DL_LIBS})
target_link_libraries(balance_ui PRIVATE balance_imgui_gl3)

# Sanitizer builds: executables that use ui/ link these suppressions directly (an object
# library's objects reach only the targets that link it directly).
add_library(balance_lsan_suppressions OBJECT lsan_suppressions.cpp)
