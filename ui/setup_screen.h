#pragma once
// The set-up screen's window content: Dear ImGui over a cleared window, the one panel of
// ui/panels/setup_panel.cpp. Its own ImGui context (ui/imgui_layer.h, as ui::Console), so it
// lives and dies with its window; the session then opens its own window with its console.

#include <SDL.h>

#include <optional>
#include <string_view>

#include "ui/imgui_layer.h"
#include "ui/panels/panels.h"
#include "ui/sdl_window.h"
#include "ui/setup_model.h"

namespace balance::ui {

class SetupScreen {
 public:
  // The window's GL context must be current. Throws std::runtime_error if the backends
  // cannot start.
  explicit SetupScreen(SdlWindow& window);
  SetupScreen(const SetupScreen&) = delete;
  SetupScreen& operator=(const SetupScreen&) = delete;

  void handleEvent(const SDL_Event& e);
  // Clears the window and draws one frame of the panel (the window's present() shows it).
  SetupActions draw(const SetupView& v, SetupFields& f);
  // A control's rectangle (window px) as drawn in the last frame: "protocol_field", "load",
  // "library_N", "subject_field", "field_N", "seed_field", "db_field", "input_<device>",
  // "fullscreen", "display_field", "start", "quit".
  std::optional<ControlRect> controlRect(std::string_view id) const;

 private:
  SdlWindow& window_;
  ImGuiLayer layer_;
  void (*clear_color_)(float, float, float, float) = nullptr;
  void (*clear_)(unsigned) = nullptr;
  void (*viewport_)(int, int, int, int) = nullptr;
};

}  // namespace balance::ui
