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
namespace BALANCE_UNITY_ID {

constexpr int kW = 1280, kH = 720;

sim::State state(std::initializer_list<double> q, int n) {
  sim::State s = sim::State::Zero(2 * n);
  int i = 0;
  for (double v : q) s[i++] = v;
  return s;
}

// The scene of the default `kind` plant at coordinates q (velocities 0), drawn into d.
View drawnAt(sim::PlantKind kind, std::initializer_list<double> q, DrawList& d) {
  const auto plant = sim::makePlant(kind);
  const Scene scene(*plant, kW, kH);
  return scene.build(state(q, plant->dof()), {}, {}, d);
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
  const View v = scene.build(state({x, psi}, 2), {}, {}, d);
  // Documented proportions: beam thickness 0.03 l1 centred on the beam line, ball radius
  // 0.05 l1 resting on the top surface: centre = x e1 + (0.015 + 0.05) l1 e2.
  const double l1 = 2.0, lift = 0.065 * l1;
  const Circle& ball = circleOf(d, "ball");
  EXPECT_NEAR(ball.radius, 0.05 * l1, 1e-12);
  EXPECT_NEAR(ball.centre.x, x * std::cos(psi) - lift * std::sin(psi), 1e-12);
  EXPECT_NEAR(ball.centre.y, x * std::sin(psi) + lift * std::cos(psi), 1e-12);
  // In pixels: the view's one scale and centre (y down); a fixed view: the scene's.
  EXPECT_EQ(v.centre.x, scene.view().centre.x);
  EXPECT_EQ(v.centre.y, scene.view().centre.y);
  const Vec2 px = v.toPixel(ball.centre);
  EXPECT_NEAR(px.x, 0.5 * kW + (ball.centre.x - v.centre.x) * v.px_per_m, 1e-9);
  EXPECT_NEAR(px.y, 0.5 * kH - (ball.centre.y - v.centre.y) * v.px_per_m, 1e-9);
}

TEST(BallBeamScene, MovingTheBallMovesItsPixelsByScaleTimesDistance) {
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  const Scene scene(*plant, kW, kH);
  DrawList a, b;
  (void)scene.build(state({0.0, 0.0}, 2), {}, {}, a);
  (void)scene.build(state({0.5, 0.0}, 2), {}, {}, b);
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
  DrawList d;
  const double x = -0.3, psi = -0.08, phi = 0.2;
  (void)drawnAt(sim::PlantKind::PendulumCartBeam, {x, psi, phi}, d);  // l1 = 2, l3 = 1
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
  DrawList d;
  const double x = 0.15, phi = 0.25;
  const View v = drawnAt(sim::PlantKind::StickCart, {x, phi}, d);  // l = 0.3 m
  const Segment& stick = segmentOf(d, "stick");
  EXPECT_NEAR(stick.a.x, x, 1e-12);
  EXPECT_NEAR(stick.a.y, 0.0, 1e-12);
  EXPECT_NEAR(stick.b.x, x + 0.3 * std::sin(phi), 1e-12);
  EXPECT_NEAR(stick.b.y, 0.3 * std::cos(phi), 1e-12);
  // No track limit: the view spans x in +-3 l = +-0.9 m around its centre, which fills 90%
  // of the width (5% margins); aimed at 0 with the base 0.15 m away, it centres on 0, so the
  // left edge of the screen is at -0.9 m / 0.9.
  EXPECT_NEAR(v.toWorld({0, 0}).x, -1.0, 1e-9);
}

// The bundled protocols' 1 m stick with no track: the view follows. Its half-width is 3 l;
// the bodies reach l sin(phi_max) + half the stick's width = 0.5175 m beside the base, so the
// view's centre may be up to slack = 3 - 0.5175 m from the base.
TEST(StickCartScene, AFollowingViewCentresOnTheAimUnlessTheStickWouldLeaveIt) {
  const auto plant = sim::makePlant(sim::PlantKind::StickCart, {{"l", 1.0}});
  const Scene scene(*plant, kW, kH);
  const double slack = 3.0 - (std::sin(0.5236) + 0.5 * 0.035);
  const double x = 8.4;
  const sim::State s = state({x, 0.1}, 2);
  EXPECT_NEAR(scene.viewAt(s, {8.0}).centre.x, 8.0, 1e-12);
  EXPECT_NEAR(scene.viewAt(s, {x + slack - 1e-6}).centre.x, x + slack - 1e-6, 1e-9);
  EXPECT_NEAR(scene.viewAt(s, {0.0}).centre.x, x - slack, 1e-9);
  EXPECT_NEAR(scene.viewAt(s, {1e6}).centre.x, x + slack, 1e-9);
  // Only horizontally, and never the scale.
  EXPECT_EQ(scene.viewAt(s, {8.0}).centre.y, scene.view().centre.y);
  EXPECT_EQ(scene.viewAt(s, {8.0}).px_per_m, scene.view().px_per_m);
  // The camera is a fifth of the stick's instability rate sqrt(6 g / l) (paper 001 eq. 2.5).
  EXPECT_NEAR(scene.cameraRate(), 0.2 * std::sqrt(6 * 9.81 / 1.0), 1e-12);
  // build() draws what viewAt() says: the stick sits at x - aim from the screen's centre.
  DrawList d;
  const View v = scene.build(s, {8.0}, {}, d);
  EXPECT_NEAR(v.toPixel(segmentOf(d, "stick").a).x - 0.5 * kW, (x - 8.0) * v.px_per_m, 1e-9);
}

// The ticks are fixed on the ground, one at every metre for the 1 m stick (the largest power
// of ten with at least 4 across the 6 m view), so the base's motion shows on a moving view:
// moving the aim by d moves every tick by -d on screen.
TEST(StickCartScene, TicksAreFixedOnTheGroundAcrossTheView) {
  const auto plant = sim::makePlant(sim::PlantKind::StickCart, {{"l", 1.0}});
  const Scene scene(*plant, kW, kH);
  const sim::State s = state({40.3, 0.0}, 2);
  DrawList a, b;
  const View va = scene.build(s, {40.0}, {}, a);
  const View vb = scene.build(s, {40.37}, {}, b);
  const auto ta = a.findAll("tick"), tb = b.findAll("tick");
  // The view is 6 m / 0.9 wide: 6 or 7 whole metres in it.
  ASSERT_GE(ta.size(), 6u);
  ASSERT_LE(ta.size(), 7u);
  for (const Shape* t : ta) {
    const auto& seg = std::get<Segment>(t->geometry);
    EXPECT_NEAR(seg.a.x, std::round(seg.a.x), 1e-9);
    EXPECT_NEAR(seg.a.x, seg.b.x, 1e-12);
    const double px = va.toPixel(seg.a).x;
    EXPECT_GE(px, 0.0);
    EXPECT_LE(px, kW);
  }
  // The same tick (41 m) in both views, 0.37 m to the left in the second.
  const auto pixelOf = [](const std::vector<const Shape*>& ticks, const View& v, double x) {
    for (const Shape* t : ticks) {
      const auto& seg = std::get<Segment>(t->geometry);
      if (std::abs(seg.a.x - x) < 1e-9) return v.toPixel(seg.a).x;
    }
    return -1e9;
  };
  EXPECT_NEAR(pixelOf(tb, vb, 41.0) - pixelOf(ta, va, 41.0), -0.37 * va.px_per_m, 1e-6);
  // The track spans the view's width, edge to edge.
  const auto& track = segmentOf(a, "track");
  EXPECT_NEAR(va.toPixel(track.a).x, 0.0, 1e-9);
  EXPECT_NEAR(va.toPixel(track.b).x, kW, 1e-9);
  // The 0.3 m stick: a 1.8 m view, ticks every 0.1 m.
  const auto short_stick = sim::makePlant(sim::PlantKind::StickCart);
  DrawList c;
  // Aimed at 0.05 m, the view shows x in [-0.95, 1.05] m.
  (void)Scene(*short_stick, kW, kH).build(state({0.0, 0.0}, 2), {0.05}, {}, c);
  EXPECT_EQ(c.findAll("tick").size(), 20u);  // -0.9, -0.8, ..., 1.0 m
  EXPECT_EQ(c.find("wall"), nullptr);        // no track, no walls
}

// A short track (x_max = 0.5 m, within 10 l of the 0.3 m stick): the fixed view shows all of
// it, with the walls just outside its ends; the cart touches a wall when the base is at
// x_max, where the plant fails ("base left the track").
TEST(StickCartScene, AShortTrackIsShownWholeBetweenItsWalls) {
  const auto plant = sim::makePlant(sim::PlantKind::StickCart, {{"x_max", 0.5}});
  const Scene scene(*plant, kW, kH);
  EXPECT_EQ(scene.cameraRate(), 0.0);
  const sim::State s = state({0.5, 0.2}, 2);
  EXPECT_EQ(scene.viewAt(s, {0.5}).centre.x, 0.0);
  EXPECT_EQ(scene.viewAt(s, {-7.0}).centre.x, 0.0);
  DrawList d;
  (void)scene.build(s, {0.5}, {}, d);
  const auto walls = d.findAll("wall");
  ASSERT_EQ(walls.size(), 2u);
  const auto& base = std::get<Polygon>(d.find("base")->geometry);
  double base_right = -1e9;
  for (const Vec2& p : base.points) base_right = std::max(base_right, p.x);
  double wall_left = 1e9;
  for (const Vec2& p : std::get<Polygon>(walls[1]->geometry).points) {
    wall_left = std::min(wall_left, p.x);
  }
  EXPECT_NEAR(base_right, wall_left, 1e-12);  // at x = x_max the cart meets the wall
  EXPECT_NEAR(wall_left, 0.5 + 0.5 * 0.3 * 0.3, 1e-12);
  ASSERT_NE(plant->failure(state({0.5001, 0.0}, 2)), nullptr);
  EXPECT_STREQ(plant->failure(state({0.5001, 0.0}, 2)), "base left the track");
}

TEST(ReactionWheelScene, WheelAtLAlongTheBodyAndMarkerTurnsWithPsi) {
  DrawList d;
  const double phi = 0.15, psi = 1.0, l = 0.3;
  (void)drawnAt(sim::PlantKind::ReactionWheel, {phi, psi}, d);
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

// The ground pattern of a following view (the stick's track and ticks) spans the whole
// width by design and is cut by the screen's edges; everything else must be on screen.
bool spansTheView(const Shape& s) {
  return s.tag == "track" || s.tag == "tick";
}

// Every vertex of every world shape the subject must see, in pixels, for a state at the
// plant's limits seen from `aim`.
void expectOnScreen(const sim::Plant& plant, const sim::State& s, const CameraAim& aim = {}) {
  const Scene scene(plant, kW, kH);
  DrawList d;
  const View view = scene.build(s, aim, {}, d);
  DrawList bodies;
  for (const Shape& sh : d.shapes()) {
    if (sh.space != Space::World || spansTheView(sh)) continue;
    if (const auto* p = std::get_if<Polygon>(&sh.geometry)) bodies.add(sh.tag, Space::World, *p);
    if (const auto* c = std::get_if<Circle>(&sh.geometry)) bodies.add(sh.tag, Space::World, *c);
    if (const auto* g = std::get_if<Segment>(&sh.geometry)) bodies.add(sh.tag, Space::World, *g);
  }
  Mesh m;
  tessellate(bodies, view, m);
  ASSERT_FALSE(m.world.empty());
  for (const Vertex& v : m.world) {
    const Vec2 p = view.toPixel({v.x, v.y});
    EXPECT_GE(p.x, -1e-6) << "state " << s.transpose() << ", aim " << aim.x;
    EXPECT_LE(p.x, kW + 1e-6) << "state " << s.transpose() << ", aim " << aim.x;
    EXPECT_GE(p.y, -1e-6) << "state " << s.transpose() << ", aim " << aim.x;
    EXPECT_LE(p.y, kH + 1e-6) << "state " << s.transpose() << ", aim " << aim.x;
  }
}

TEST(Scenes, EveryStateWithinTheLimitsFitsOnScreen) {
  const double a = 0.5236;  // 30 deg
  // Fixed views: whatever the camera's aim.
  for (const CameraAim aim : {CameraAim{0.0}, CameraAim{1e3}}) {
    const auto ball = sim::makePlant(sim::PlantKind::BallBeam);
    for (double x : {-1.0, 1.0}) {
      for (double psi : {-a, a}) expectOnScreen(*ball, state({x, psi}, 2), aim);
    }
    const auto cart = sim::makePlant(sim::PlantKind::PendulumCartBeam);
    for (double x : {-1.0, 1.0}) {
      for (double psi : {-a, a}) {
        for (double tilt : {-a, a}) expectOnScreen(*cart, state({x, psi, tilt - psi}, 3), aim);
      }
    }
    const auto wheel = sim::makePlant(sim::PlantKind::ReactionWheel);
    for (double phi : {-0.349066, 0.349066}) expectOnScreen(*wheel, state({phi, 2.0}, 2), aim);
    // A short track: the fixed view holds the whole of it and its walls.
    const auto stick = sim::makePlant(sim::PlantKind::StickCart, {{"x_max", 0.5}});
    for (double x : {-0.5, 0.5}) {
      for (double phi : {-a, a}) expectOnScreen(*stick, state({x, phi}, 2), aim);
    }
  }
}

// No track (paper 001, the bundled stick protocols): the base drifts without bound (issue
// 19: 2.95 m out at 10 s, 8.4 m at 28 s in a model session), and the stick stays in view
// wherever the base is and wherever the camera aims, lagging or far off.
TEST(Scenes, TheStickStaysInViewForAnyBasePosition) {
  const double a = 0.5236;
  for (double l : {0.3, 1.0, 3.0}) {
    const auto stick = sim::makePlant(sim::PlantKind::StickCart, {{"l", l}});
    for (double x : {-1e3, -8.4, 0.0, 2.95, 8.4, 1e3}) {
      for (double offset : {0.0, 0.4 * l, -2.0 * l, 1e3}) {
        for (double phi : {-a, a}) expectOnScreen(*stick, state({x, phi}, 2), {x + offset});
      }
    }
  }
  // A long track (beyond 10 l): the view follows, and the wall at its end comes into view.
  const auto track = sim::makePlant(sim::PlantKind::StickCart, {{"x_max", 5.0}});
  for (double x : {-5.0, 5.0}) {
    for (double phi : {-a, a}) expectOnScreen(*track, state({x, phi}, 2), {0.0});
  }
}

TEST(Scenes, ScaleIsSetByThePlantNotTheState) {
  const auto plant = sim::makePlant(sim::PlantKind::PendulumCartBeam);
  const Scene scene(*plant, kW, kH);
  const View before = scene.view();
  DrawList d;
  const View v = scene.build(state({0.9, 0.4, -0.3}, 3), {}, {}, d);
  EXPECT_EQ(v.px_per_m, before.px_per_m);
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
  (void)scene.build(state({0, 0}, 2), {}, o, d);
  const Shape* target = d.find("target");
  ASSERT_NE(target, nullptr);
  const auto& band = std::get<Polygon>(target->geometry);
  EXPECT_NEAR(band.points[0].x, -0.2, 1e-12);  // psi = 0: along x
  EXPECT_NEAR(band.points[1].x, 0.3, 1e-12);
  ASSERT_NE(d.find("message"), nullptr);
  EXPECT_EQ(d.find("message")->space, Space::Screen);
  EXPECT_EQ(std::get<Text>(d.find("countdown")->geometry).text, "3");
  DrawList plain;
  (void)scene.build(state({0, 0}, 2), {}, {}, plain);
  EXPECT_EQ(plain.find("target"), nullptr);
  EXPECT_EQ(plain.find("message"), nullptr);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::ui
