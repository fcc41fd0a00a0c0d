// Scene of paper 001's stick balanced on a horizontally moving base.
//
// The base point (x, 0) is the stick's lower end; the stick leans towards +x when phi > 0
// (sim/stick_cart.h), so its top is at (x + l sin phi, l cos phi). The base is drawn as a
// cart below that point on a track with a tick at every multiple of tick_spacing, fixed on
// the ground, so the base's motion shows even when the view moves with it.
//
// Two views (StickCartGeometry::follows):
// - fixed, when the plant's track is short (x_max within kFixedViewTrack stick lengths):
//   the whole track, with a wall just outside each end (the base fails when |x| > x_max,
//   "base left the track", which is when the cart reaches a wall);
// - following, otherwise: the view centres on the camera's aim (ui/follow_camera.h, a
//   critically damped follower of the displayed base position), moved just enough to keep
//   the base within `slack` of its centre, so the stick is in view for any base position
//   and speed. Walls of a long track are drawn when they come into view.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/stick_cart.h"
#include "ui/color.h"
#include "ui/scene.h"
#include "ui/scenes/shapes.h"
#include "ui/scenes/stick_cart_geometry.h"

namespace balance::ui {

using namespace shapes;

namespace {

// The largest power of ten that fits at least 4 times into `span` (m).
double tickSpacing(double span) {
  return std::pow(10.0, std::floor(std::log10(span / 4.0)));
}

}  // namespace

StickCartGeometry::StickCartGeometry(double l_, double g, double phi_max, double x_max_)
    : l(l_),
      stick_width(0.035 * l_),
      cart_width(0.30 * l_),
      cart_height(0.12 * l_),
      x_max(x_max_),
      wall_width(0.04 * l_),
      wall_height(0.25 * l_),
      tick_length(0.06 * l_),
      tick_width(0.012 * l_),
      follows(x_max_ > kFixedViewTrack * l_),
      reach(std::max(0.5 * cart_width,
                     l_ * std::sin(std::min(phi_max, 0.5 * std::numbers::pi)) + 0.5 * stick_width)),
      half_span(follows ? kFollowHalfSpan * l_
                        : x_max_ + std::max(reach, 0.5 * cart_width + wall_width)),
      slack(half_span - reach),
      tick_spacing(tickSpacing(2.0 * half_span)),
      camera_rate(follows ? kCameraRateFraction * std::sqrt(6.0 * g / l_) : 0.0) {}

namespace {

class StickCartScene final : public PlantScene {
 public:
  explicit StickCartScene(const sim::StickCart::Params& p) : g_(p.l, p.g, p.phi_max, p.x_max) {}

  WorldBox bounds() const override {
    return {-g_.half_span, g_.half_span, -g_.cart_height - 0.1 * g_.l, 1.1 * g_.l};
  }

  Vec2 viewCentre(const sim::State& shown, const CameraAim& aim) const override {
    const WorldBox b = bounds();
    const double cy = 0.5 * (b.y_min + b.y_max);
    if (!g_.follows) return {0.0, cy};
    const double x = shown[0];
    return {std::clamp(aim.x, x - g_.slack, x + g_.slack), cy};
  }

  double cameraRate() const override { return g_.camera_rate; }

  void draw(const sim::State& s, const std::optional<TargetZone>& target, const View& view,
            DrawList& out) const override {
    const double x = s[0], phi = s[1];
    drawGround(view, out);
    const double track_y = g_.trackY();
    if (target) {
      out.add("target", Space::World,
              rect({0, track_y}, {1, 0}, {0, 1}, target->lo, target->hi, 0, 0.6 * g_.cart_height,
                   palette::kTarget));
    }
    out.add("base", Space::World,
            rect({x, 0}, {1, 0}, {0, 1}, -0.5 * g_.cart_width, 0.5 * g_.cart_width, -g_.cart_height,
                 0, palette::kCart));
    const Vec2 tip{x + g_.l * std::sin(phi), g_.l * std::cos(phi)};
    out.add("stick", Space::World, Segment{{x, 0}, tip, g_.stick_width, palette::kRod, true});
  }

 private:
  // The track across the visible width (up to the walls), its ticks and the walls in view.
  void drawGround(const View& view, DrawList& out) const {
    const double track_y = g_.trackY();
    const double wall_outer = g_.wallInner() + g_.wall_width;
    const double lo = std::max(view.toWorld({0, 0}).x, -wall_outer);
    const double hi = std::min(view.toWorld({static_cast<double>(view.width_px), 0}).x, wall_outer);
    if (lo >= hi) return;
    out.add("track", Space::World,
            Segment{{lo, track_y}, {hi, track_y}, 0.02 * g_.l, palette::kGround, false});
    const double step = g_.tick_spacing;
    for (double k = std::ceil(lo / step); k * step <= hi; k += 1.0) {
      out.add("tick", Space::World,
              Segment{{k * step, track_y},
                      {k * step, track_y - g_.tick_length},
                      g_.tick_width,
                      palette::kGround,
                      false});
    }
    for (double side : {-1.0, 1.0}) {
      const double inner = side * g_.wallInner(), outer = side * wall_outer;
      if (std::max(inner, outer) < lo || std::min(inner, outer) > hi) continue;
      out.add("wall", Space::World,
              rect({0, track_y}, {1, 0}, {0, 1}, std::min(inner, outer), std::max(inner, outer),
                   -g_.tick_length, g_.wall_height, palette::kPivot));
    }
  }

  StickCartGeometry g_;
};

}  // namespace

std::unique_ptr<PlantScene> makeStickCartScene(const sim::StickCart& p) {
  return std::make_unique<StickCartScene>(p.parameters());
}

}  // namespace balance::ui
