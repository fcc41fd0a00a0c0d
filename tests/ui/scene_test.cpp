// The draw list of each plant's scene: every body is where the state says, in world
// coordinates and in pixels, with the proportions documented in ui/scenes/*; the scale is
// fixed by the plant, never by the state; every state within the plant's limits fits on
// screen. No GL here.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/ball_beam.h"
#include "sim/pendulum_cart_beam.h"
#include "sim/plant_registry.h"
#include "sim/reaction_wheel_pendulum.h"
#include "sim/stick_cart.h"
#include "ui/scene.h"
#include "ui/tessellate.h"

namespace balance::ui {
namespace {

constexpr int kW = 1280, kH = 720;

sim::State state(std::initializer_list<double> q, int n) {
  sim::State s = sim::State::Zero(2 * n);
  int i = 0;
  for (double v : q) s[i++] = v;
  return s;
}

const Circle& circleOf(const DrawList& d, const char* tag) {
  const Shape* s = d.find(tag);
  EXPECT_NE(s, nullptr) << tag;
  return std::get<Circle>(s->geometry);
}
const Segment& segmentOf(const DrawList& d, const char* tag) {
  const Shape* s = d.find(tag);
  EXPECT_NE(s, nullptr) << tag;
  return std::get<Segment>(s->geometry);
}

TEST(BallBeamScene, BallRestsOnTheBeamAtX) {
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);  // l1 = 2 m
  const Scene scene(*plant, kW, kH);
  DrawList d;
  const double x = 0.4, psi = 0.12;
  scene.build(state({x, psi}, 2), {}, d);
  // Documented proportions: beam thickness 0.03 l1 centred on the beam line, ball radius
  // 0.05 l1 resting on the top surface: centre = x e1 + (0.015 + 0.05) l1 e2.
  const double l1 = 2.0, lift = 0.065 * l1;
  const Circle& ball = circleOf(d, "ball");
  EXPECT_NEAR(ball.radius, 0.05 * l1, 1e-12);
  EXPECT_NEAR(ball.centre.x, x * std::cos(psi) - lift * std::sin(psi), 1e-12);
  EXPECT_NEAR(ball.centre.y, x * std::sin(psi) + lift * std::cos(psi), 1e-12);
  // In pixels: the view's one scale and centre (y down).
  const View& v = scene.view();
  const Vec2 px = v.toPixel(ball.centre);
  EXPECT_NEAR(px.x, 0.5 * kW + (ball.centre.x - v.centre.x) * v.px_per_m, 1e-9);
  EXPECT_NEAR(px.y, 0.5 * kH - (ball.centre.y - v.centre.y) * v.px_per_m, 1e-9);
}

TEST(BallBeamScene, MovingTheBallMovesItsPixelsByScaleTimesDistance) {
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  const Scene scene(*plant, kW, kH);
  DrawList a, b;
  scene.build(state({0.0, 0.0}, 2), {}, a);
  scene.build(state({0.5, 0.0}, 2), {}, b);
  const Vec2 pa = scene.view().toPixel(circleOf(a, "ball").centre);
  const Vec2 pb = scene.view().toPixel(circleOf(b, "ball").centre);
  EXPECT_NEAR(pb.x - pa.x, 0.5 * scene.view().px_per_m, 1e-9);
  EXPECT_NEAR(pb.y - pa.y, 0.0, 1e-9);
  // The layout (ui/scenes/see_saw_scene.cpp) spans 1.2 l1 = 2.4 m horizontally; vertically
  // from the ground (support 0.5 l1 sin(psi_max) + 0.05 l1, ground line 0.01 l1) to the top
  // of a ball on the beam at the stop (0.5 l1 sin(psi_max) + 0.015 l1 + 0.1 l1); it fills
  // 90% of the tighter direction.
  const double sin_max = std::sin(0.5236);
  const double height = (sin_max + 0.05 * 2 + 0.01 * 2) + (sin_max + 0.03 + 0.2);
  EXPECT_NEAR(scene.view().px_per_m, std::min(0.9 * kW / 2.4, 0.9 * kH / height), 1e-9);
}

TEST(PendulumCartBeamScene, PendulumTiltsByPsiPlusPhi) {
  const auto plant = sim::makePlant(sim::PlantKind::PendulumCartBeam);  // l1 = 2, l3 = 1
  const Scene scene(*plant, kW, kH);
  DrawList d;
  const double x = -0.3, psi = -0.08, phi = 0.2;
  scene.build(state({x, psi, phi}, 3), {}, d);
  const double l1 = 2.0, l3 = 1.0, lift = (0.015 + 0.05) * l1;  // half thickness + cart height
  const Segment& rod = segmentOf(d, "pendulum");
  EXPECT_NEAR(rod.a.x, x * std::cos(psi) - lift * std::sin(psi), 1e-12);
  EXPECT_NEAR(rod.a.y, x * std::sin(psi) + lift * std::cos(psi), 1e-12);
  // Counterclockwise tilt psi + phi from vertical: the top moves towards -x.
  EXPECT_NEAR(rod.b.x - rod.a.x, -l3 * std::sin(psi + phi), 1e-12);
  EXPECT_NEAR(rod.b.y - rod.a.y, l3 * std::cos(psi + phi), 1e-12);
  ASSERT_NE(d.find("cart"), nullptr);
}

TEST(StickCartScene, StickLeansTowardsPlusXForPositivePhi) {
  const auto plant = sim::makePlant(sim::PlantKind::StickCart);  // l = 0.3 m
  const Scene scene(*plant, kW, kH);
  DrawList d;
  const double x = 0.15, phi = 0.25;
  scene.build(state({x, phi}, 2), {}, d);
  const Segment& stick = segmentOf(d, "stick");
  EXPECT_NEAR(stick.a.x, x, 1e-12);
  EXPECT_NEAR(stick.a.y, 0.0, 1e-12);
  EXPECT_NEAR(stick.b.x, x + 0.3 * std::sin(phi), 1e-12);
  EXPECT_NEAR(stick.b.y, 0.3 * std::cos(phi), 1e-12);
  // No track limit: the scene spans x in +-3 l = +-0.9 m, which fills 90% of the width
  // (5% margins), so the left edge of the screen is at -0.9 m / 0.9.
  EXPECT_NEAR(scene.view().toWorld({0, 0}).x, -1.0, 1e-9);
}

TEST(ReactionWheelScene, WheelAtLAlongTheBodyAndMarkerTurnsWithPsi) {
  const auto plant = sim::makePlant(sim::PlantKind::ReactionWheel);
  const Scene scene(*plant, kW, kH);
  DrawList d;
  const double phi = 0.15, psi = 1.0, l = 0.3;
  scene.build(state({phi, psi}, 2), {}, d);
  const double r = std::sqrt(0.0044546 / 0.23);  // ring of mass m_d and inertia J_d
  const Circle& wheel = circleOf(d, "wheel");
  EXPECT_NEAR(wheel.centre.x, -l * std::sin(phi), 1e-12);
  EXPECT_NEAR(wheel.centre.y, l * std::cos(phi), 1e-12);
  EXPECT_NEAR(wheel.radius + 0.5 * wheel.outline, r, 1e-12);
  const Circle& marker = circleOf(d, "wheel_marker");
  EXPECT_NEAR(marker.centre.x - wheel.centre.x, -0.8 * r * std::sin(psi), 1e-12);
  EXPECT_NEAR(marker.centre.y - wheel.centre.y, 0.8 * r * std::cos(psi), 1e-12);
  EXPECT_EQ(d.findAll("spoke").size(), 3u);
}

// Every vertex of every world shape, in pixels, for states at the plant's limits.
void expectOnScreen(const sim::Plant& plant, const sim::State& s) {
  const Scene scene(plant, kW, kH);
  DrawList d;
  scene.build(s, {}, d);
  Mesh m;
  tessellate(d, scene.view(), m);
  ASSERT_FALSE(m.world.empty());
  for (const Vertex& v : m.world) {
    const Vec2 p = scene.view().toPixel({v.x, v.y});
    EXPECT_GE(p.x, -1e-6) << "state " << s.transpose();
    EXPECT_LE(p.x, kW + 1e-6) << "state " << s.transpose();
    EXPECT_GE(p.y, -1e-6) << "state " << s.transpose();
    EXPECT_LE(p.y, kH + 1e-6) << "state " << s.transpose();
  }
}

TEST(Scenes, EveryStateWithinTheLimitsFitsOnScreen) {
  const double a = 0.5236;  // 30 deg
  const auto ball = sim::makePlant(sim::PlantKind::BallBeam);
  for (double x : {-1.0, 1.0}) {
    for (double psi : {-a, a}) expectOnScreen(*ball, state({x, psi}, 2));
  }
  const auto cart = sim::makePlant(sim::PlantKind::PendulumCartBeam);
  for (double x : {-1.0, 1.0}) {
    for (double psi : {-a, a}) {
      for (double tilt : {-a, a}) expectOnScreen(*cart, state({x, psi, tilt - psi}, 3));
    }
  }
  const auto wheel = sim::makePlant(sim::PlantKind::ReactionWheel);
  for (double phi : {-0.349066, 0.349066}) expectOnScreen(*wheel, state({phi, 2.0}, 2));
  const auto stick = sim::makePlant(sim::PlantKind::StickCart, {{"x_max", 0.5}});
  for (double x : {-0.5, 0.5}) {
    for (double phi : {-a, a}) expectOnScreen(*stick, state({x, phi}, 2));
  }
}

TEST(Scenes, ScaleIsSetByThePlantNotTheState) {
  const auto plant = sim::makePlant(sim::PlantKind::PendulumCartBeam);
  const Scene scene(*plant, kW, kH);
  const View before = scene.view();
  DrawList d;
  scene.build(state({0.9, 0.4, -0.3}, 3), {}, d);
  EXPECT_EQ(scene.view().px_per_m, before.px_per_m);
  // A longer beam gets a smaller scale: lengths stay proportional to the model's.
  const auto longer = sim::makePlant(sim::PlantKind::PendulumCartBeam, {{"l1", 4.0}});
  EXPECT_LT(Scene(*longer, kW, kH).view().px_per_m, before.px_per_m);
}

TEST(Scenes, OverlayAddsTargetMessageAndCountdown) {
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  const Scene scene(*plant, kW, kH);
  DrawList d;
  SceneOverlay o;
  o.target = TargetZone{-0.2, 0.3};
  o.message = "trial 4 of 20";
  o.countdown = "3";
  scene.build(state({0, 0}, 2), o, d);
  const Shape* target = d.find("target");
  ASSERT_NE(target, nullptr);
  const auto& band = std::get<Polygon>(target->geometry);
  EXPECT_NEAR(band.points[0].x, -0.2, 1e-12);  // psi = 0: along x
  EXPECT_NEAR(band.points[1].x, 0.3, 1e-12);
  ASSERT_NE(d.find("message"), nullptr);
  EXPECT_EQ(d.find("message")->space, Space::Screen);
  EXPECT_EQ(std::get<Text>(d.find("countdown")->geometry).text, "3");
  DrawList plain;
  scene.build(state({0, 0}, 2), {}, plain);
  EXPECT_EQ(plain.find("target"), nullptr);
  EXPECT_EQ(plain.find("message"), nullptr);
}

}  // namespace
}  // namespace balance::ui
