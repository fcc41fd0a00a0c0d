#pragma once
// Proportions of the stick-on-a-cart scene (ui/scenes/stick_cart_scene.cpp).

namespace balance::ui {

struct StickCartGeometry {
  StickCartGeometry(double l, double x_max);

  double l;            // m, stick length
  double stick_width;  // m
  double cart_width;   // m
  double cart_height;  // m, the cart hangs below the base point (x, 0)
  double half_span;    // m, the view shows x in [-half_span, half_span]
};

}  // namespace balance::ui
