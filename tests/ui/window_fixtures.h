#pragma once
// Fixture helpers of the tests that open real windows under a private Xvfb (tests/lab/,
// tests/ui/launcher_test.cpp): the shared X server, what a window shows (X-server
// screenshots, the centroid of a colour), the README's screenshots, SDL's virtual joystick,
// and a click on a console control through the X server (XTest).

#include <SDL.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "tests/ui/keep_gl_loaded.h"
#include "tests/ui/x11_screen.h"
#include "tests/ui/xvfb_server.h"
#include "ui/color.h"
#include "ui/console_model.h"
#include "ui/image.h"

namespace balance::testing {

// One X server for the whole test program (the first call's screen size).
inline XvfbServer& sharedXvfb(const char* screen = "1280x800x24") {
  static XvfbServer server(screen);
  keepGlLibrariesLoaded();
  return server;
}

// The window's pixels as the X server shows them.
inline XShot grabWindow(SDL_Window* win) {
  int x = 0, y = 0, w = 0, h = 0;
  SDL_GetWindowPosition(win, &x, &y);
  SDL_GetWindowSize(win, &w, &h);
  return grabScreen(x, y, w, h);
}

struct Centroid {
  double x = 0, y = 0;
  int n = 0;
};

// The centre (px) and count of the pixels within `tol` (per channel, 0-255) of colour `c`.
inline Centroid blob(const XShot& s, const ui::Color& c, int tol = 30) {
  const int r = int(c.r * 255 + 0.5), g = int(c.g * 255 + 0.5), b = int(c.b * 255 + 0.5);
  Centroid out;
  for (int y = 0; y < s.h; ++y) {
    for (int x = 0; x < s.w; ++x) {
      const std::uint32_t p = s.at(x, y);
      if (std::abs(int(p >> 16) - r) <= tol && std::abs(int((p >> 8) & 255) - g) <= tol &&
          std::abs(int(p & 255) - b) <= tol) {
        out.x += x + 0.5;
        out.y += y + 0.5;
        ++out.n;
      }
    }
  }
  if (out.n > 0) {
    out.x /= out.n;
    out.y /= out.n;
  }
  return out;
}

// BALANCE_DOCS_DIR set: the screenshot as DIR/name (the README's pictures).
inline void saveDocsPng(const XShot& s, const std::string& name) {
  const char* dir = std::getenv("BALANCE_DOCS_DIR");
  if (dir == nullptr || *dir == '\0') return;
  ui::Image img;
  img.width = s.w;
  img.height = s.h;
  img.rgba.resize(std::size_t(s.w) * s.h * 4);
  for (int y = 0; y < s.h; ++y) {
    for (int x = 0; x < s.w; ++x) {
      const std::uint32_t p = s.at(x, y);
      std::uint8_t* q = &img.rgba[(std::size_t(y) * s.w + x) * 4];
      q[0] = std::uint8_t(p >> 16);
      q[1] = std::uint8_t(p >> 8);
      q[2] = std::uint8_t(p);
      q[3] = 255;
    }
  }
  ui::writePng((std::filesystem::path(dir) / name).string(), img);
}

// SDL's virtual game controller (SDL 2.26): a recognised controller without hardware.
class VirtualJoystick {
 public:
  // Starts SDL's joystick subsystems (heard in the background) and plugs one in.
  void start() {
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    ASSERT_EQ(SDL_InitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER), 0);
    attach();
  }
  void stop() {
    if (joy_ != nullptr) detach();
    SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER);
  }
  void attach() {
    index_ = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, 6, 15, 1);
    ASSERT_GE(index_, 0) << SDL_GetError();
    joy_ = SDL_JoystickOpen(index_);
    ASSERT_NE(joy_, nullptr);
  }
  void detach() {
    SDL_JoystickClose(joy_);
    joy_ = nullptr;
    SDL_JoystickDetachVirtual(index_);
  }
  // Sets the axis and waits 2 ms: the session loop reads joysticks on a thread of its own
  // every 0.5 ms (ui/input/joystick_poller.h), so a move is queued by then, as a device's
  // would be, and the next frame drains it.
  void setAxis(Sint16 v) {
    moveAxis(v);
    SDL_Delay(2);
  }
  // Sets the axis, no wait (a reporter thread keeping its own schedule).
  void moveAxis(Sint16 v) { SDL_JoystickSetVirtualAxis(joy_, 0, v); }
  // Presses (down) or releases joystick button `b`, no wait; SDL's virtual controller maps
  // its buttons 0, 1, 2, 3, ... to the controller's a, b, x, y, ...
  void setButton(int b, bool down) { SDL_JoystickSetVirtualButton(joy_, b, down ? 1 : 0); }

 private:
  SDL_Joystick* joy_ = nullptr;
  int index_ = -1;
};

// A click on a control of `window` at `r` (window px): pointer there, press, release, with
// three frames after each so SDL and ImGui see every step.
inline void clickAt(SDL_Window* window, const ui::ControlRect& r,
                    const std::function<void()>& frame) {
  int wx = 0, wy = 0;
  SDL_GetWindowPosition(window, &wx, &wy);
  fakeMotion(wx + static_cast<int>(r.cx()), wy + static_cast<int>(r.cy()));
  for (int i = 0; i < 3; ++i) frame();
  fakeButton(true);
  for (int i = 0; i < 3; ++i) frame();
  fakeButton(false);
  for (int i = 0; i < 3; ++i) frame();
}

}  // namespace balance::testing
