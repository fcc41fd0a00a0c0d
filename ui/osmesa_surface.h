#pragma once
// Off-screen surface: a GL 3.3 core context rendering into a buffer in memory (OSMesa,
// llvmpipe). No display needed: golden-image tests and `balancelab render` use it.

#include <cstdint>
#include <memory>
#include <vector>

#include "ui/image.h"
#include "ui/surface.h"

namespace balance::ui {

class OsMesaSurface final : public Surface {
 public:
  // Throws std::runtime_error if OSMesa cannot create a 3.3 core context.
  OsMesaSurface(int width, int height);
  ~OsMesaSurface() override;
  OsMesaSurface(const OsMesaSurface&) = delete;
  OsMesaSurface& operator=(const OsMesaSurface&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  GetProcAddressFn procAddress() const override;
  void makeCurrent() override;
  void present() override;  // glFinish: the buffer then holds the frame (bottom-up rows)
  bool hasVsync() const override { return false; }
  double refreshHz() const override { return 0.0; }

  // The frame after present(), top-down. Read from OSMesa's buffer, which equals what
  // glReadPixels returns (bottom-up rows, TOOLCHAIN.md) at a tenth of its cost here
  // (glReadPixels through llvmpipe: ~20 ms at 1280x720; this copy: ~1 ms).
  Image capture() const;

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace balance::ui
