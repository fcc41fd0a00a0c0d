#pragma once
// The experimenter console: Dear ImGui over the subject's scene in the same window (or alone
// in a second window, phase 2), drawn with ImGui's OpenGL3 backend loaded through SDL's
// getProcAddress. F1 hides and shows it.

#include <SDL.h>

#include <array>
#include <optional>
#include <string_view>

#include "ui/console_model.h"
#include "ui/imgui_layer.h"
#include "ui/panels/panels.h"
#include "ui/sdl_window.h"

namespace balance::ui {

class Console {
 public:
  // The window's GL context must be current. Throws std::runtime_error if the backends
  // cannot start.
  explicit Console(SdlWindow& window);
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  void handleEvent(const SDL_Event& e);
  // Builds and draws one frame of the console into the current framebuffer.
  ConsoleActions draw(const ConsoleModel& m);

  bool visible() const { return visible_; }
  void setVisible(bool v) { visible_ = v; }
  // A control's rectangle (window px) as drawn in the last frame ("pause", "resume",
  // "restart", "quit"; session panel: "start", "pause", "abort_trial", "abort_session",
  // "note_field", "log_note"), if it was drawn.
  std::optional<ControlRect> controlRect(std::string_view id) const;

 private:
  SdlWindow& window_;
  ImGuiLayer layer_;
  bool visible_ = true;
  std::array<char, 256> note_{};  // the session panel's note field
};

}  // namespace balance::ui
