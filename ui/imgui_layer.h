#pragma once
// One Dear ImGui context on an SDL window's GL context: ImGui's SDL2 and OpenGL3 backends,
// the GL functions loaded through SDL's getProcAddress, no imgui.ini (the layout is the
// program's, the same every run). The experimenter console (ui/console.h) and the set-up
// screen (ui/setup_screen.h) each own one, so each lives and dies with its window.

#include <SDL.h>

#include <optional>
#include <string>
#include <string_view>

#include "ui/panels/panels.h"
#include "ui/sdl_window.h"

struct ImGuiContext;

namespace balance::ui {

class ImGuiLayer {
 public:
  // The window's GL context must be current. `what` names the owner in errors ("the
  // console"). Throws std::runtime_error if the GL functions or the backends cannot start.
  ImGuiLayer(SdlWindow& window, const std::string& what);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void handleEvent(const SDL_Event& e);
  // Between the two, the owner's panels are built (ImGui:: calls go to this context) and
  // record their controls' rectangles in rects().
  void beginFrame();
  void endFrame();  // renders the frame into the current framebuffer
  ControlRects& rects() { return rects_; }
  // A control's rectangle (window px) as drawn in the last frame, if it was drawn.
  std::optional<ControlRect> controlRect(std::string_view id) const;

 private:
  ImGuiContext* ctx_ = nullptr;
  ControlRects rects_;  // of the frame being built, then of the last one
};

}  // namespace balance::ui
