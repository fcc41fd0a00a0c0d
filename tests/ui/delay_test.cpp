// The imposed visual delay, measured on screen: a step in the scripted input appears in the
// rendered pixels exactly tau later in sim time, for several tau, within one physics step.
//
// Setup: the ball on the see-saw under angle control (paper 000 scheme 1), so the beam's
// angle follows the input within one physics step (the step's constant-rate move). The
// input steps from 0 to 1 at t0 (beam angle 0 -> 0.2 rad). Frames are rendered off-screen
// at sim times on a fine grid, each showing Simulation::shownAt(t) as the renderer does;
// the beam's height in one pixel column near its end is read from the pixels, and the time
// at which it has moved half way is found by linear interpolation between frames.
//
// Expected: the plant's angle ramps over [t0, t0 + dt] and the history interpolates
// linearly between steps, so the displayed beam crosses half way at t0 + tau + dt/2.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/plant_registry.h"
#include "sim/simulation.h"
#include "tests/ui/offscreen.h"
#include "ui/color.h"

namespace balance::ui {
namespace {
namespace BALANCE_UNITY_ID {

constexpr int kW = 320, kH = 180;
constexpr double kDt = 1e-3;       // s, physics step
constexpr double kT0 = 0.300;      // s, input step time (a step boundary)
constexpr double kGrid = kDt / 8;  // s, frame spacing around the expected crossing
constexpr double kAngle = 0.2;     // rad, beam angle after the step (input gain)

testing::Offscreen& offscreen() {
  static testing::Offscreen o(kW, kH);
  return o;
}

// Row (px, continuous) of the beam's centre in pixel column `col`: centroid of beam-coloured
// pixels in that column.
double beamRow(const Image& img, int col) {
  const int r = static_cast<int>(palette::kBeam.r * 255 + 0.5);
  const int g = static_cast<int>(palette::kBeam.g * 255 + 0.5);
  const int b = static_cast<int>(palette::kBeam.b * 255 + 0.5);
  double sum = 0, w = 0;
  for (int y = 0; y < img.height; ++y) {
    const auto* p = img.pixel(col, y);
    // Weight by closeness to the beam's colour, so anti-aliased edges count partly.
    const double d = (std::abs(p[0] - r) + std::abs(p[1] - g) + std::abs(p[2] - b)) / 3.0;
    const double weight = std::max(0.0, 1.0 - d / 80.0);
    sum += weight * (y + 0.5);
    w += weight;
  }
  return w > 0 ? sum / w : std::nan("");
}

struct Crossing {
  double t = 0;            // s, sim time at which the displayed beam moved half way
  double moved_early = 0;  // px, largest movement seen before tau + t0 - 1 ms
};

Crossing measure(double tau) {
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  sim::SimulationSpec spec;
  spec.actuation = sim::Actuation::Position;
  // The papers' ideal angle scheme: the step becomes a one-step ramp, so what is measured is
  // the display's delay alone (the hand servo would add its own lag, sim/servo.h).
  spec.actuator.servo.kind = sim::ServoKind::Ideal;
  spec.mapping.gain = kAngle;
  spec.visual_delay = tau;
  sim::Simulation s(plant, spec);
  const Scene scene(*plant, kW, kH);
  const int col = static_cast<int>(scene.view().toPixel({0.85, 0}).x);

  const auto input = [](double t) { return t < kT0 - 1e-12 ? 0.0 : 1.0; };
  const auto frameAt = [&](double t) {
    while (s.time() < t - 1e-12) s.step(input(s.time()));
    DrawList d;
    const View v = scene.build(s.shownAt(t).state, {}, {}, d);
    return beamRow(offscreen().render(d, v), col);
  };
  const double before = frameAt(0.0);
  Crossing c;
  // Coarse frames up to 1 ms before the expected onset: nothing may move.
  for (double t = 0.0; t < kT0 + tau - kDt; t += 0.01) {
    c.moved_early = std::max(c.moved_early, std::abs(frameAt(t) - before));
  }
  c.moved_early = std::max(c.moved_early, std::abs(frameAt(kT0 + tau - kDt) - before));
  // The beam's final row, well after the step has shown.
  sim::Simulation probe(plant, spec);
  const double after = [&] {
    while (probe.time() < kT0 + tau + 0.01) probe.step(input(probe.time()));
    DrawList d;
    const View v = scene.build(probe.shownAt(kT0 + tau + 0.005).state, {}, {}, d);
    return beamRow(offscreen().render(d, v), col);
  }();
  const double half = 0.5 * (before + after);
  double t_prev = kT0 + tau - 2 * kDt;
  double row_prev = frameAt(t_prev);
  c.t = std::nan("");
  for (double t = t_prev + kGrid; t <= kT0 + tau + 3 * kDt; t += kGrid) {
    const double row = frameAt(t);
    if ((row - half) * (row_prev - half) <= 0 && row != row_prev) {
      c.t = t_prev + (half - row_prev) / (row - row_prev) * (t - t_prev);
      break;
    }
    t_prev = t;
    row_prev = row;
  }
  EXPECT_GT(std::abs(after - before), 10.0) << "the beam's end must move visibly";
  return c;
}

TEST(VisualDelay, InputStepAppearsOnScreenExactlyTauLater) {
  const Crossing ref = measure(0.0);
  ASSERT_FALSE(std::isnan(ref.t));
  EXPECT_NEAR(ref.t, kT0 + 0.5 * kDt, kDt);
  // Whole-step and fractional delays, short and long.
  for (double tau : {0.040, 0.0425, 0.1, 0.2137, 0.5}) {
    const Crossing c = measure(tau);
    ASSERT_FALSE(std::isnan(c.t)) << "tau = " << tau;
    std::printf(
        "tau = %.4f s: step shown at %.6f s, %.6f s after the undelayed display "
        "(error %+.1f us)\n",
        tau, c.t, c.t - ref.t, 1e6 * (c.t - ref.t - tau));
    EXPECT_NEAR(c.t - ref.t, tau, kDt) << "tau = " << tau;
    EXPECT_NEAR(c.t, kT0 + tau + 0.5 * kDt, kDt) << "tau = " << tau;
    EXPECT_LT(c.moved_early, 0.5) << "the step showed before t0 + tau (tau = " << tau << ")";
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::ui
