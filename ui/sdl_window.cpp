#include "ui/sdl_window.h"

#include <cstdlib>
#include <stdexcept>

namespace balance::ui {

namespace {

GlProc sdlProc(const char* name) {
  return reinterpret_cast<GlProc>(SDL_GL_GetProcAddress(name));
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + SDL_GetError());
}

}  // namespace

SdlWindow::SdlWindow(const WindowConfig& c) {
  const bool driver_chosen = std::getenv("SDL_VIDEODRIVER") != nullptr;
  if (!driver_chosen && std::getenv("DISPLAY") == nullptr &&
      std::getenv("WAYLAND_DISPLAY") == nullptr) {
    // No X or Wayland session: only the console's direct rendering (KMS/DRM) can show a
    // window; probing the others would print their own complaints.
    SDL_SetHint(SDL_HINT_VIDEODRIVER, "kmsdrm");
  }
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {  // reference-counted; quit in the destructor
    fail("cannot open a window (no display? set DISPLAY, or use `balancelab render`)");
  }
  // Without a display SDL 2.26 falls back to its invisible "offscreen" driver: a window
  // nobody can see is an error unless that was asked for (SDL_VIDEODRIVER=offscreen).
  const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
  if ((driver == "offscreen" || driver == "dummy") && !driver_chosen) {
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    throw std::runtime_error(
        "cannot open a window: no display found (set DISPLAY; "
        "SDL_VIDEODRIVER=offscreen runs invisibly on purpose; "
        "`balancelab render` needs no display)");
  }
  if (c.display < 0 || c.display >= SDL_GetNumVideoDisplays()) {
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    throw std::runtime_error("display " + std::to_string(c.display) + " does not exist (" +
                             std::to_string(SDL_GetNumVideoDisplays()) + " found)");
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);
  SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 0);
  Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI;
  if (c.fullscreen) flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
  SDL_Rect bounds{};
  SDL_GetDisplayBounds(c.display, &bounds);
  const int x =
      c.x < 0 || c.fullscreen ? SDL_WINDOWPOS_CENTERED_DISPLAY(c.display) : bounds.x + c.x;
  const int y =
      c.y < 0 || c.fullscreen ? SDL_WINDOWPOS_CENTERED_DISPLAY(c.display) : bounds.y + c.y;
  window_ = SDL_CreateWindow(c.title.c_str(), x, y, c.width, c.height, flags);
  if (window_ == nullptr) {
    const std::string why = SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    throw std::runtime_error("cannot create the window: " + why);
  }
  gl_ = SDL_GL_CreateContext(window_);
  if (gl_ == nullptr) {
    SDL_DestroyWindow(window_);
    const std::string why = SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    throw std::runtime_error("cannot create a GL 3.3 core context: " + why);
  }
  makeCurrent();
  vsync_ = c.vsync && SDL_GL_SetSwapInterval(1) == 0;
  if (!vsync_) SDL_GL_SetSwapInterval(0);
  SDL_DisplayMode mode{};
  if (SDL_GetWindowDisplayMode(window_, &mode) == 0 && mode.refresh_rate > 0) {
    refresh_hz_ = mode.refresh_rate;
  }
  finish_ = reinterpret_cast<void (*)()>(SDL_GL_GetProcAddress("glFinish"));
}

SdlWindow::~SdlWindow() {
  if (gl_ != nullptr) SDL_GL_DeleteContext(gl_);
  if (window_ != nullptr) SDL_DestroyWindow(window_);
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

int SdlWindow::width() const {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_, &w, &h);
  return w;
}

int SdlWindow::height() const {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(window_, &w, &h);
  return h;
}

GetProcAddressFn SdlWindow::procAddress() const {
  return &sdlProc;
}

void SdlWindow::makeCurrent() {
  if (SDL_GL_MakeCurrent(window_, gl_) != 0) fail("SDL_GL_MakeCurrent failed");
}

void SdlWindow::present() {
  SDL_GL_SwapWindow(window_);
  // With a software rasterizer or no vsync the swap returns before the frame is done;
  // waiting here makes the present time mean "on its way to the screen" (TOOLCHAIN.md).
  if (finish_ != nullptr) finish_();
}

std::string SdlWindow::driver() const {
  const char* d = SDL_GetCurrentVideoDriver();
  return d ? d : "";
}

}  // namespace balance::ui
