#pragma once
// Off-screen rendering for tests: one OSMesa surface and renderer per size, reused.

#include <map>
#include <memory>
#include <utility>

#include "ui/gl/gl_renderer.h"
#include "ui/osmesa_surface.h"
#include "ui/scene.h"

namespace balance::testing {

class Offscreen {
 public:
  Offscreen(int w, int h) : surface_(w, h), renderer_(surface_.procAddress()) {}

  ui::Image render(const ui::DrawList& list, const ui::View& view) {
    surface_.makeCurrent();
    renderer_.render(list, view);
    surface_.present();
    return surface_.capture();
  }
  ui::Image render(const ui::Scene& scene, const sim::State& s, const ui::SceneOverlay& o = {},
                   const ui::CameraAim& aim = {}) {
    ui::DrawList list;
    const ui::View view = scene.build(s, aim, o, list);
    return render(list, view);
  }
  ui::GlRenderer& renderer() { return renderer_; }
  ui::OsMesaSurface& surface() { return surface_; }

 private:
  ui::OsMesaSurface surface_;
  ui::GlRenderer renderer_;
};

// Centroid (px, continuous coordinates) of the pixels within `tol` of colour c, weighted
// equally; count = 0 if none.
struct Blob {
  double x = 0, y = 0;
  int count = 0;
};

inline Blob colourBlob(const ui::Image& img, const ui::Color& c, int tol = 40) {
  const int r = static_cast<int>(c.r * 255 + 0.5), g = static_cast<int>(c.g * 255 + 0.5),
            b = static_cast<int>(c.b * 255 + 0.5);
  Blob blob;
  double sx = 0, sy = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.pixel(x, y);
      if (std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++blob.count;
      }
    }
  }
  if (blob.count > 0) {
    blob.x = sx / blob.count;
    blob.y = sy / blob.count;
  }
  return blob;
}

}  // namespace balance::testing
