// Scenes of paper 000's two see-saw models: the ball on the beam (model 1) and the
// pendulum-cart on the beam (model 2).
//
// Geometry (all in metres, scaled by the beam length l1 so any parameter set looks alike):
// the beam's centre line passes through the pivot at the origin, as in the model; the ball
// and the cart are point masses on that line in the model, and are drawn resting on the
// beam's top surface, i.e. offset along the beam's normal by half the beam's thickness (plus
// the ball's radius, or the cart's height for the pendulum's pin). Angles: psi and phi are
// counterclockwise; the pendulum's tilt from vertical is psi + phi (sim/pendulum_cart_beam.h).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/ball_beam.h"
#include "sim/pendulum_cart_beam.h"
#include "ui/color.h"
#include "ui/scene.h"
#include "ui/scenes/see_saw_geometry.h"
#include "ui/scenes/shapes.h"

namespace balance::ui {

using namespace shapes;

SeeSawGeometry::SeeSawGeometry(double l1_, double psi_max)
    : l1(l1_),
      thickness(0.03 * l1_),
      ball_radius(0.05 * l1_),
      cart_width(0.10 * l1_),
      cart_height(0.05 * l1_),
      // The support is tall enough that the beam's end clears the ground at the stop.
      support_height(0.5 * l1_ * std::sin(std::min(psi_max, std::numbers::pi / 3)) + 0.03 * l1_ +
                     0.02 * l1_),
      psi_limit(std::min(psi_max, std::numbers::pi / 3)) {}

Vec2 SeeSawGeometry::onTop(double x, double psi, double height) const {
  return add(scale(dir(psi), x), scale(up(psi), 0.5 * thickness + height));
}

void SeeSawGeometry::drawBeam(double psi, const std::optional<TargetZone>& target,
                              DrawList& out) const {
  const Vec2 o{0, 0};
  // Ground and the triangular support under the pivot.
  out.add("ground", Space::World,
          Segment{{-0.6 * l1, -support_height},
                  {0.6 * l1, -support_height},
                  0.01 * l1,
                  palette::kGround,
                  false});
  out.add("support", Space::World,
          Polygon{{{0, 0}, {-0.08 * l1, -support_height}, {0.08 * l1, -support_height}},
                  palette::kPivot});
  out.add("beam", Space::World,
          rect(o, dir(psi), up(psi), -0.5 * l1, 0.5 * l1, -0.5 * thickness, 0.5 * thickness,
               palette::kBeam));
  if (target) {
    // A band on the beam's top surface, moving with the beam.
    out.add("target", Space::World,
            rect(o, dir(psi), up(psi), target->lo, target->hi, 0.5 * thickness,
                 0.5 * thickness + 0.6 * thickness, palette::kTarget));
  }
  out.add("pivot", Space::World, Circle{o, 0.3 * thickness, palette::kPivot, 0});
}

double SeeSawGeometry::topOfBeamReach() const {
  return 0.5 * l1 * std::sin(psi_limit) + 0.5 * thickness;
}

namespace {

class BallBeamScene final : public PlantScene {
 public:
  explicit BallBeamScene(const sim::BallBeam::Params& p) : g_(p.l1, p.psi_max) {}

  WorldBox bounds() const override {
    return {-0.6 * g_.l1, 0.6 * g_.l1, -g_.support_height - 0.01 * g_.l1,
            g_.topOfBeamReach() + 2.0 * g_.ball_radius};
  }

  void draw(const sim::State& s, const std::optional<TargetZone>& target, const View& /*view*/,
            DrawList& out) const override {
    const double x = s[0], psi = s[1];
    g_.drawBeam(psi, target, out);
    out.add("ball", Space::World,
            Circle{g_.onTop(x, psi, g_.ball_radius), g_.ball_radius, palette::kBall, 0});
  }

 private:
  SeeSawGeometry g_;
};

class PendulumCartBeamScene final : public PlantScene {
 public:
  explicit PendulumCartBeamScene(const sim::PendulumCartBeam::Params& p)
      : g_(p.l1, p.psi_max), l3_(p.l3) {}

  WorldBox bounds() const override {
    return {-0.6 * g_.l1, 0.6 * g_.l1, -g_.support_height - 0.01 * g_.l1,
            g_.topOfBeamReach() + g_.cart_height + 1.05 * l3_};
  }

  void draw(const sim::State& s, const std::optional<TargetZone>& target, const View& /*view*/,
            DrawList& out) const override {
    const double x = s[0], psi = s[1], phi = s[2];
    g_.drawBeam(psi, target, out);
    out.add("cart", Space::World,
            rect(g_.onTop(x, psi, 0), dir(psi), up(psi), -0.5 * g_.cart_width, 0.5 * g_.cart_width,
                 0, g_.cart_height, palette::kCart));
    const Vec2 pin = g_.onTop(x, psi, g_.cart_height);
    const Vec2 tip = add(pin, scale(up(psi + phi), l3_));
    out.add("pendulum", Space::World,
            Segment{pin, tip, std::max(0.01 * g_.l1, 0.02 * l3_), palette::kRod, true});
    out.add("pin", Space::World, Circle{pin, 0.3 * g_.thickness, palette::kPivot, 0});
  }

 private:
  SeeSawGeometry g_;
  double l3_;
};

}  // namespace

std::unique_ptr<PlantScene> makeBallBeamScene(const sim::BallBeam& p) {
  return std::make_unique<BallBeamScene>(p.parameters());
}

std::unique_ptr<PlantScene> makePendulumCartBeamScene(const sim::PendulumCartBeam& p) {
  return std::make_unique<PendulumCartBeamScene>(p.parameters());
}

}  // namespace balance::ui
