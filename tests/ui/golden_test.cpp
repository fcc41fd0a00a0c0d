// Golden images: each plant's scene at a known state, rendered off-screen (OSMesa), equals
// the stored reference in tests/ui/golden/ within a small pixel tolerance; and the rendered
// bodies are where the draw list puts them, measured from the pixels.
//
// Regenerate the references only on purpose (a deliberate change of the scenes' look):
//   BALANCE_UPDATE_GOLDEN=1 build/dev/tests/ui/ui_golden_test
// then look at every image in tests/ui/golden/ before committing them.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "sim/plant_registry.h"
#include "tests/ui/offscreen.h"
#include "ui/color.h"
#include "ui/image.h"

namespace balance::ui {
namespace {
namespace BALANCE_UNITY_ID {

constexpr int kW = 640, kH = 360;

// A pixel "differs" when a channel is off by more than kChannelTol; an image matches when
// at most kMaxDifferingFraction of its pixels differ and the mean channel error is below
// kMaxMeanError. (Anti-aliased edges may vary by a level or two across Mesa builds; a body
// moved by one pixel changes hundreds of edge pixels by much more.)
constexpr int kChannelTol = 24;
constexpr double kMaxDifferingFraction = 5e-4;
constexpr double kMaxMeanError = 0.25;

struct Diff {
  double differing_fraction = 1;
  double mean_error = 255;
};

Diff compare(const Image& a, const Image& b) {
  Diff d;
  if (a.width != b.width || a.height != b.height) return d;
  long differing = 0;
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int e = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
      worst = std::max(worst, e);
      sum += e;
    }
    if (worst > kChannelTol) ++differing;
  }
  const double n = static_cast<double>(a.rgba.size() / 4);
  d.differing_fraction = differing / n;
  d.mean_error = sum / (4 * n);
  return d;
}

bool matches(const Diff& d) {
  return d.differing_fraction <= kMaxDifferingFraction && d.mean_error <= kMaxMeanError;
}

testing::Offscreen& offscreen() {
  static testing::Offscreen o(kW, kH);
  return o;
}

sim::State state(const sim::Plant& p, std::initializer_list<double> q) {
  sim::State s = sim::State::Zero(p.stateSize());
  int i = 0;
  for (double v : q) s[i++] = v;
  return s;
}

struct Case {
  const char* name;
  sim::PlantKind plant;
  std::initializer_list<double> q;
  SceneOverlay overlay;
  sim::ParamOverrides params = {};
  CameraAim aim = {};
};

const Case kCases[] = {
    {"ball_beam",
     sim::PlantKind::BallBeam,
     {0.4, 0.12},
     {TargetZone{-0.2, 0.2}, "trial 4 of 20", ""}},
    {"ball_beam_countdown", sim::PlantKind::BallBeam, {0.0, 0.0}, {std::nullopt, "get ready", "3"}},
    {"pendulum_cart_beam", sim::PlantKind::PendulumCartBeam, {-0.3, -0.08, 0.2}, {}},
    {"stick_cart", sim::PlantKind::StickCart, {0.15, 0.25}, {TargetZone{-0.1, 0.1}, "", ""}},
    // The bundled protocols' 1 m stick with its base drifted 37.6 m out (no track), the
    // camera 0.4 m behind it (the lag 2 v / w of a 0.3 m/s drift): ticks every metre.
    {"stick_cart_far", sim::PlantKind::StickCart, {37.6, -0.15}, {}, {{"l", 1.0}}, {37.2}},
    // A 0.5 m track (fixed view): the base near the right wall.
    {"stick_cart_track", sim::PlantKind::StickCart, {0.42, 0.2}, {}, {{"x_max", 0.5}}, {}},
    {"reaction_wheel", sim::PlantKind::ReactionWheel, {0.15, 1.0}, {TargetZone{-0.1, 0.1}, "", ""}},
};

class Golden : public ::testing::TestWithParam<Case> {};

TEST_P(Golden, MatchesTheReference) {
  const Case& c = GetParam();
  const auto plant = sim::makePlant(c.plant, c.params);
  const Scene scene(*plant, kW, kH);
  const Image img = offscreen().render(scene, state(*plant, c.q), c.overlay, c.aim);
  const std::string ref = std::string(BALANCE_GOLDEN_DIR) + "/" + c.name + ".png";
  if (std::getenv("BALANCE_UPDATE_GOLDEN") != nullptr) {
    writePng(ref, img, 9);
    GTEST_SKIP() << "wrote " << ref;
  }
  const Image want = readPng(ref);
  const Diff d = compare(img, want);
  if (!matches(d)) {
    const std::string got = ::testing::TempDir() + std::string(c.name) + "_actual.png";
    writePng(got, img);
    ADD_FAILURE() << c.name << ": " << d.differing_fraction * 100 << "% of pixels differ, mean "
                  << "error " << d.mean_error << "; rendered image in " << got;
  }
  // Opaque everywhere (the blending keeps alpha at 255).
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(GoldenTolerance, OneCentimetreOfBallTravelIsCaught) {
  // The tolerance must not hide a real change: the ball moved by 1 cm (2.4 px here).
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  const Scene scene(*plant, kW, kH);
  const SceneOverlay o{TargetZone{-0.2, 0.2}, "trial 4 of 20", ""};
  const Image a = offscreen().render(scene, state(*plant, {0.40, 0.12}), o);
  const Image b = offscreen().render(scene, state(*plant, {0.41, 0.12}), o);
  EXPECT_TRUE(matches(compare(a, a)));
  EXPECT_FALSE(matches(compare(a, b)));
}

// The ball's pixels are centred where the scene's view maps the ball's centre, for several
// states (sub-pixel: the centroid of a disc of ~27 px radius).
TEST(RenderedPixels, BallCentroidIsWhereTheStateSays) {
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  const Scene scene(*plant, kW, kH);
  for (const auto& q : {std::pair{0.0, 0.0}, std::pair{0.4, 0.12}, std::pair{-0.7, -0.3}}) {
    DrawList d;
    const View v = scene.build(state(*plant, {q.first, q.second}), {}, {}, d);
    const Image img = offscreen().render(d, v);
    const Vec2 want = v.toPixel(std::get<Circle>(d.find("ball")->geometry).centre);
    const testing::Blob blob = testing::colourBlob(img, palette::kBall);
    ASSERT_GT(blob.count, 100);
    EXPECT_NEAR(blob.x, want.x, 0.25) << "x = " << q.first << ", psi = " << q.second;
    EXPECT_NEAR(blob.y, want.y, 0.25) << "x = " << q.first << ", psi = " << q.second;
  }
}

TEST(RenderedPixels, WheelMarkerAndStickTipAreWhereTheStateSays) {
  const auto wheel = sim::makePlant(sim::PlantKind::ReactionWheel);
  const Scene ws(*wheel, kW, kH);
  DrawList d;
  const View wv = ws.build(state(*wheel, {0.15, 2.0}), {}, {}, d);
  Image img = offscreen().render(d, wv);
  Vec2 want = wv.toPixel(std::get<Circle>(d.find("wheel_marker")->geometry).centre);
  testing::Blob blob = testing::colourBlob(img, palette::kMarker, 30);
  ASSERT_GT(blob.count, 10);
  EXPECT_NEAR(blob.x, want.x, 0.5);
  EXPECT_NEAR(blob.y, want.y, 0.5);

  const auto stick = sim::makePlant(sim::PlantKind::StickCart);
  const Scene ss(*stick, kW, kH);
  DrawList s;
  const View sv = ss.build(state(*stick, {0.1, 0.3}), {}, {}, s);
  img = offscreen().render(s, sv);
  // The stick is the only light-grey body: its pixel centroid is the stick's midpoint.
  const auto& seg = std::get<Segment>(s.find("stick")->geometry);
  want = sv.toPixel({0.5 * (seg.a.x + seg.b.x), 0.5 * (seg.a.y + seg.b.y)});
  blob = testing::colourBlob(img, palette::kRod, 30);
  ASSERT_GT(blob.count, 100);
  EXPECT_NEAR(blob.x, want.x, 0.5);
  EXPECT_NEAR(blob.y, want.y, 0.5);
}

TEST(Renderer, EdgesAreAntiAliasedWithTheRightCoverage) {
  // Along the pixel row through the ball's centre, each pixel's blend between background and
  // ball colour is the fraction of it the disc covers (a one-pixel box filter), so the sum of
  // those fractions across the edge is where the edge is, to a tenth of a pixel, whatever
  // its sub-pixel position.
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  const Scene scene(*plant, kW, kH);
  const double px = 1.0 / scene.view().px_per_m;
  int partial = 0;
  for (double shift : {0.0, 0.25, 0.5, 0.75}) {
    DrawList d;
    const View v = scene.build(state(*plant, {0.3 + shift * px, 0.0}), {}, {}, d);
    const Image img = offscreen().render(d, v);
    const auto& ball = std::get<Circle>(d.find("ball")->geometry);
    const Vec2 c = v.toPixel(ball.centre);
    const double r = v.pixels(ball.radius);
    const int y = static_cast<int>(c.y);
    const double dy = (y + 0.5) - c.y;
    const double edge = c.x + std::sqrt(r * r - dy * dy);
    const int x0 = static_cast<int>(edge) - 3;
    const double bg = palette::kBackground.b * 255, fg = palette::kBall.b * 255;
    double covered = 0;
    for (int x = x0; x <= x0 + 6; ++x) {
      const double f = (img.pixel(x, y)[2] - bg) / (fg - bg);
      covered += f;
      if (f > 0.05 && f < 0.95) ++partial;
    }
    EXPECT_NEAR(covered, edge - x0, 0.1) << "shift " << shift << " px";
  }
  EXPECT_GE(partial, 2);  // intermediate values exist (no hard, aliased edge)
}

TEST(OsMesaSurface, CaptureEqualsGlReadPixels) {
  const auto plant = sim::makePlant(sim::PlantKind::ReactionWheel);
  const Scene scene(*plant, kW, kH);
  const Image a = offscreen().render(scene, state(*plant, {0.1, 0.5}));
  const Image b = offscreen().renderer().readPixels(kW, kH);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_TRUE(a.rgba == b.rgba);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::ui
