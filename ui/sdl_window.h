#pragma once
// On-screen surface: an SDL2 window with a GL 3.3 core context, windowed or full screen on
// a chosen display. Vsync is requested; where the platform refuses it (Xvfb:
// SDL_GL_SetSwapInterval fails, TOOLCHAIN.md) hasVsync() is false and the real-time loop
// paces frames itself.

#include <SDL.h>

#include <string>

#include "ui/image.h"
#include "ui/surface.h"

namespace balance::ui {

struct WindowConfig {
  std::string title = "balancelab";
  int width = 1280;  // px (ignored in full screen: the display's size)
  int height = 720;  // px
  bool fullscreen = false;
  int display = 0;     // index of the display (monitor) to open on
  int x = -1, y = -1;  // px from the display's top-left corner; -1: centred on the display
  bool vsync = true;   // request vsync (swap interval 1)
};

class SdlWindow final : public Surface {
 public:
  // Initialises SDL's video subsystem if needed. Throws std::runtime_error with SDL's reason
  // (no display, no GL 3.3 core, bad display index). SDL's invisible fallback drivers
  // (offscreen, dummy) are refused unless SDL_VIDEODRIVER names them.
  explicit SdlWindow(const WindowConfig& config);
  ~SdlWindow() override;
  SdlWindow(const SdlWindow&) = delete;
  SdlWindow& operator=(const SdlWindow&) = delete;

  int width() const override;  // drawable size (px)
  int height() const override;
  GetProcAddressFn procAddress() const override;
  void makeCurrent() override;
  void present() override;  // SDL_GL_SwapWindow, then glFinish so the return marks presentation
  bool hasVsync() const override { return vsync_; }
  double refreshHz() const override { return refresh_hz_; }

  SDL_Window* handle() const { return window_; }
  SDL_GLContext context() const { return gl_; }
  std::string driver() const;  // SDL video driver ("x11", "offscreen", ...)

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext gl_ = nullptr;
  bool vsync_ = false;
  double refresh_hz_ = 0;
  void (*finish_)() = nullptr;
};

}  // namespace balance::ui
