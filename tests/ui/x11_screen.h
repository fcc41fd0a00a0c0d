#pragma once
// The X server's side of the window tests: what is on screen, and injected pointer input
// (XTest). X11 headers stay in x11_screen.cpp (their macros clash with Eigen's).

#include <cstdint>
#include <string>
#include <vector>

namespace balance::testing {

struct XShot {
  int w = 0, h = 0;
  std::vector<std::uint32_t> rgb;  // 0xRRGGBB, row-major from the top-left
  std::uint32_t at(int x, int y) const { return rgb[std::size_t(y) * w + x]; }
};

// The root window's pixels in the rectangle (x, y, w, h), screen coordinates.
XShot grabScreen(int x, int y, int w, int h);
// Moves the pointer to (x, y) (screen coordinates).
void fakeMotion(int x, int y);
// Presses (down = true) or releases the left button.
void fakeButton(bool down);
// Types letters, digits, spaces and / . - _ (US layout; Shift for capitals and _): key
// presses to the window under the pointer (without a window manager, X's focus follows the
// pointer).
void fakeType(const std::string& text);

}  // namespace balance::testing
