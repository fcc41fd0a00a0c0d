#pragma once
// Proportions and view of the stick-on-a-cart scene (ui/scenes/stick_cart_scene.cpp), public
// so tests can compute where a body must appear.

namespace balance::ui {

struct StickCartGeometry {
  // A track of half-length x_max (the plant's limit) within kFixedViewTrack stick lengths is
  // shown whole in a fixed view; otherwise (paper 001's base has no track: x_max = 1e9 by
  // default) the view follows the base.
  static constexpr double kFixedViewTrack = 10.0;  // stick lengths
  // The following view's half-width, in stick lengths.
  static constexpr double kFollowHalfSpan = 3.0;
  // The camera's natural frequency as a fraction of the stick's instability rate
  // sqrt(6 g / l) (paper 001 eq. 2.5): a critically damped follower 5 times slower than the
  // stick moves with 1/26 of the base's motion at that rate (|H| = w^2 / (w^2 + W^2)), so
  // the subject's corrections show almost whole on screen while a drift is followed.
  static constexpr double kCameraRateFraction = 0.2;

  StickCartGeometry(double l, double g, double phi_max, double x_max);

  double l;            // m, stick length
  double stick_width;  // m
  double cart_width;   // m
  double cart_height;  // m, the cart hangs below the base point (x, 0)
  double x_max;        // m, the track's half-length: the base fails beyond it
  double wall_width;   // m, a wall stands just outside each end of the track
  double wall_height;  // m, above the track
  double tick_length;  // m, below the track
  double tick_width;   // m
  bool follows;        // the view follows the base (else it is fixed on the whole track)
  // m, how far the bodies reach left or right of the base point while |phi| <= phi_max:
  // the stick leaning over (l sin phi + half its width) or half the cart.
  double reach;
  double half_span;  // m, the view shows at least x in [centre - half_span, centre + half_span]
  // m, how far a following view's centre may be from the base with the bodies still inside
  // the half-span: half_span - reach.
  double slack;
  double tick_spacing;  // m, ticks on the track at every multiple: the largest power of ten
                        // that puts at least 4 across the view
  double camera_rate;   // rad/s, the following camera's natural frequency (0: fixed view)

  double trackY() const { return -cart_height; }
  // Inner face of the wall at +x_max (the cart touches it when the base is at x_max).
  double wallInner() const { return x_max + 0.5 * cart_width; }
};

}  // namespace balance::ui
