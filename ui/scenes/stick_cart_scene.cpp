// Scene of paper 001's stick balanced on a horizontally moving base.
//
// The base point (x, 0) is the stick's lower end; the stick leans towards +x when phi > 0
// (sim/stick_cart.h), so its top is at (x + l sin phi, l cos phi). The base is drawn as a
// cart below that point on a track. The view is fixed (never follows the base): it spans the
// base's allowed travel when the plant has a nearby limit (x_max), otherwise +-3 l.

#include <algorithm>
#include <cmath>

#include "sim/stick_cart.h"
#include "ui/color.h"
#include "ui/scene.h"
#include "ui/scenes/shapes.h"
#include "ui/scenes/stick_cart_geometry.h"

namespace balance::ui {

using namespace shapes;

StickCartGeometry::StickCartGeometry(double l_, double x_max)
    : l(l_),
      stick_width(0.035 * l_),
      cart_width(0.30 * l_),
      cart_height(0.12 * l_),
      half_span(x_max <= 10.0 * l_ ? 1.1 * x_max + 0.5 * 0.30 * l_ : 3.0 * l_) {}

namespace {

class StickCartScene final : public PlantScene {
 public:
  explicit StickCartScene(const sim::StickCart::Params& p) : g_(p.l, p.x_max) {}

  WorldBox bounds() const override {
    return {-g_.half_span, g_.half_span, -g_.cart_height - 0.1 * g_.l, 1.1 * g_.l};
  }

  void draw(const sim::State& s, const std::optional<TargetZone>& target,
            DrawList& out) const override {
    const double x = s[0], phi = s[1];
    const double track_y = -g_.cart_height;
    out.add("track", Space::World,
            Segment{{-g_.half_span, track_y},
                    {g_.half_span, track_y},
                    0.02 * g_.l,
                    palette::kGround,
                    false});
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
  StickCartGeometry g_;
};

}  // namespace

std::unique_ptr<PlantScene> makeStickCartScene(const sim::StickCart& p) {
  return std::make_unique<StickCartScene>(p.parameters());
}

}  // namespace balance::ui
