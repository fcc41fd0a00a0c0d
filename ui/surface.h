#pragma once
// Where the renderer draws: an SDL2 window or an OSMesa buffer, behind one interface
// (one .cpp each: ui/osmesa_surface.cpp, ui/sdl_window.cpp). Both give a GL 3.3 core
// context and the getProcAddress that loads its functions.

#include "ui/gl/gl_proc.h"

namespace balance::ui {

class Surface {
 public:
  virtual ~Surface() = default;
  virtual int width() const = 0;   // px, drawable size
  virtual int height() const = 0;  // px
  virtual GetProcAddressFn procAddress() const = 0;
  virtual void makeCurrent() = 0;
  // Shows the frame: swaps buffers (window) or waits for the GPU (OSMesa). Returns when the
  // frame has been handed to the display.
  virtual void present() = 0;
  // True when present() waits for the display's vertical blank. Xvfb and OSMesa have none;
  // the real-time loop then paces frames itself (lab/realtime/frame_pacer.h).
  virtual bool hasVsync() const = 0;
  // Display refresh rate (Hz), 0 when unknown or headless.
  virtual double refreshHz() const = 0;
};

}  // namespace balance::ui
