#include "tests/ui/x11_screen.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

#include <stdexcept>
#include <string>

namespace balance::testing {

namespace {

struct Connection {
  Connection() : d(XOpenDisplay(nullptr)) {
    if (d == nullptr) throw std::runtime_error("cannot open the X display");
  }
  ~Connection() { XCloseDisplay(d); }
  Display* d;
};

}  // namespace

XShot grabScreen(int x, int y, int w, int h) {
  Connection c;
  XImage* img = XGetImage(c.d, DefaultRootWindow(c.d), x, y, static_cast<unsigned>(w),
                          static_cast<unsigned>(h), AllPlanes, ZPixmap);
  if (img == nullptr) throw std::runtime_error("XGetImage failed");
  XShot s;
  s.w = w;
  s.h = h;
  s.rgb.reserve(std::size_t(w) * h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      s.rgb.push_back(static_cast<std::uint32_t>(XGetPixel(img, i, j)) & 0xFFFFFFu);
    }
  }
  XDestroyImage(img);
  return s;
}

void fakeMotion(int x, int y) {
  Connection c;
  XTestFakeMotionEvent(c.d, -1, x, y, 0);
  XSync(c.d, False);
}

void fakeButton(bool down) {
  Connection c;
  XTestFakeButtonEvent(c.d, 1, down ? True : False, 0);
  XSync(c.d, False);
}

void fakeType(const std::string& text) {
  Connection c;
  const KeyCode shift = XKeysymToKeycode(c.d, XK_Shift_L);
  for (char ch : text) {
    // The keysym of the key that types `ch`, and whether it needs Shift (US layout).
    std::string name(1, ch);
    bool shifted = false;
    if (ch == ' ') name = "space";
    if (ch == '/') name = "slash";
    if (ch == '.') name = "period";
    if (ch == '-') name = "minus";
    if (ch == '_') name = "minus", shifted = true;
    if (ch >= 'A' && ch <= 'Z') name = std::string(1, char(ch - 'A' + 'a')), shifted = true;
    const KeyCode code = XKeysymToKeycode(c.d, XStringToKeysym(name.c_str()));
    if (code == 0 || (shifted && shift == 0)) throw std::runtime_error("no key for '" + name + "'");
    if (shifted) XTestFakeKeyEvent(c.d, shift, True, 0);
    XTestFakeKeyEvent(c.d, code, True, 0);
    XTestFakeKeyEvent(c.d, code, False, 0);
    if (shifted) XTestFakeKeyEvent(c.d, shift, False, 0);
  }
  XSync(c.d, False);
}

}  // namespace balance::testing
