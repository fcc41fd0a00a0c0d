#pragma once
// World (metres, y up) to pixels (origin top-left, y down): one uniform scale, chosen once
// per scene so that lengths on screen are proportional to lengths in the model.
//
// Pixel coordinates are continuous: pixel (i, j) covers [i, i+1) x [j, j+1), so its centre
// is at (i + 0.5, j + 0.5).

#include "ui/draw_list.h"

namespace balance::ui {

struct WorldBox {
  double x_min = -1, x_max = 1;  // m
  double y_min = -1, y_max = 1;  // m
};

struct View {
  int width_px = 0;
  int height_px = 0;
  Vec2 centre;          // m, the world point at the surface's centre
  double px_per_m = 1;  // px per metre

  Vec2 toPixel(Vec2 w) const {
    return {0.5 * width_px + (w.x - centre.x) * px_per_m,
            0.5 * height_px - (w.y - centre.y) * px_per_m};
  }
  Vec2 toWorld(Vec2 p) const {
    return {centre.x + (p.x - 0.5 * width_px) / px_per_m,
            centre.y - (p.y - 0.5 * height_px) / px_per_m};
  }
  double pixels(double metres) const { return metres * px_per_m; }
};

// What a following view aims at, from the displayed history (ui/follow_camera.h): the world
// x (m) the view would centre on. A scene with a fixed view ignores it; a following scene
// may move its centre away from it to keep the plant in view (ui/scenes/stick_cart_scene.cpp).
struct CameraAim {
  double x = 0;  // m
};

// The largest scale at which `box` fits in width x height with `margin` (a fraction of each
// side) left free, centred.
View fitView(const WorldBox& box, int width_px, int height_px, double margin = 0.05);

}  // namespace balance::ui
