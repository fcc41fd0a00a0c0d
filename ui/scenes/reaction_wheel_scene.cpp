// Scene of paper 003's reaction-wheel pendulum.
//
// The pivot A is at the origin; the body points from A towards the wheel's axle at distance
// l, tilted phi from vertical, counterclockwise positive: axle = l (-sin phi, cos phi). The
// wheel's absolute angle psi is also counterclockwise (the motor's torque acts +Q on the
// wheel and -Q on the body, sim/reaction_wheel_pendulum.h); three spokes and a rim marker
// make its rotation visible. The wheel is drawn with the radius of a ring of mass m_d and
// inertia J_d about its axle, r = sqrt(J_d / m_d).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/reaction_wheel_pendulum.h"
#include "ui/color.h"
#include "ui/scene.h"
#include "ui/scenes/reaction_wheel_geometry.h"
#include "ui/scenes/shapes.h"

namespace balance::ui {

using namespace shapes;

ReactionWheelGeometry::ReactionWheelGeometry(double l_, double J_d, double m_d)
    : l(l_),
      wheel_radius(std::sqrt(J_d / m_d)),
      rim_width(0.15 * std::sqrt(J_d / m_d)),
      body_width(0.06 * l_),
      stand_height(0.25 * l_) {}

Vec2 ReactionWheelGeometry::axle(double phi) const {
  return scale(up(phi), l);
}

Vec2 ReactionWheelGeometry::marker(double phi, double psi) const {
  return add(axle(phi), scale(up(psi), 0.8 * wheel_radius));
}

namespace {

class ReactionWheelScene final : public PlantScene {
 public:
  explicit ReactionWheelScene(const sim::ReactionWheelPendulum::Params& p)
      : g_(p.l, p.J_d, p.m_d) {}

  WorldBox bounds() const override {
    const double reach = g_.l + g_.wheel_radius;
    return {-reach, reach, -g_.stand_height - 0.02 * g_.l, reach + 0.05 * g_.l};
  }

  void draw(const sim::State& s, const std::optional<TargetZone>& target, const View& /*view*/,
            DrawList& out) const override {
    const double phi = s[0], psi = s[1];
    const double reach = g_.l + g_.wheel_radius;
    out.add("ground", Space::World,
            Segment{{-reach, -g_.stand_height},
                    {reach, -g_.stand_height},
                    0.02 * g_.l,
                    palette::kGround,
                    false});
    out.add("stand", Space::World,
            Polygon{{{0, 0}, {-0.15 * g_.l, -g_.stand_height}, {0.15 * g_.l, -g_.stand_height}},
                    palette::kPivot});
    if (target) {
      // A wedge of the allowed angles around the pivot.
      Polygon wedge{{{0, 0}}, palette::kTarget};
      constexpr int kSteps = 24;
      for (int i = 0; i <= kSteps; ++i) {
        const double a = target->lo + (target->hi - target->lo) * i / kSteps;
        wedge.points.push_back(scale(up(a), reach));
      }
      out.add("target", Space::World, std::move(wedge));
    }
    const Vec2 a = g_.axle(phi);
    out.add("body", Space::World, Segment{{0, 0}, a, g_.body_width, palette::kRod, true});
    out.add("wheel", Space::World,
            Circle{a, g_.wheel_radius - 0.5 * g_.rim_width, palette::kWheel, g_.rim_width});
    for (int k = 0; k < 3; ++k) {
      const double angle = psi + 2.0 * std::numbers::pi * k / 3.0;
      out.add("spoke", Space::World,
              Segment{a, add(a, scale(up(angle), g_.wheel_radius - g_.rim_width)),
                      0.4 * g_.rim_width, palette::kWheel, false});
    }
    out.add("wheel_marker", Space::World,
            Circle{g_.marker(phi, psi), 0.6 * g_.rim_width, palette::kMarker, 0});
    out.add("pivot", Space::World, Circle{{0, 0}, 0.6 * g_.body_width, palette::kPivot, 0});
    out.add("axle", Space::World, Circle{a, 0.6 * g_.body_width, palette::kPivot, 0});
  }

 private:
  ReactionWheelGeometry g_;
};

}  // namespace

std::unique_ptr<PlantScene> makeReactionWheelScene(const sim::ReactionWheelPendulum& p) {
  return std::make_unique<ReactionWheelScene>(p.parameters());
}

}  // namespace balance::ui
