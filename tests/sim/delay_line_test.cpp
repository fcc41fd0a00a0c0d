// sim/delay_line: the visual feedback delay.

#include "sim/delay_line.h"

#include <gtest/gtest.h>

#include <cmath>

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double dt = 1e-3;

State sampleOf(double t) {
  State s(2);
  s << std::sin(3.0 * t), 2.0 * t - 1.0;
  return s;
}

DelayLine filled(int steps, int capacity) {
  DelayLine d(2, capacity);
  d.reset(sampleOf(0.0));
  for (int k = 0; k <= steps; ++k) d.push(sampleOf(k * dt));
  return d;
}

// A delay of a whole number of steps reads the stored sample exactly.
TEST(DelayLine, WholeStepDelayIsExact) {
  const DelayLine d = filled(1000, 2000);
  for (double tau : {0.0, 0.001, 0.08, 0.25, 0.999}) {
    const State got = d.readAt(1.0 - tau, dt, Interpolation::Linear);
    const State want = sampleOf(std::round((1.0 - tau) / dt) * dt);
    EXPECT_EQ(got[0], want[0]) << "tau " << tau;
    EXPECT_EQ(got[1], want[1]) << "tau " << tau;
  }
}

// Between samples the read is the linear interpolant: exact for a linear trajectory, and
// within dt^2/8 max|f''| of a curved one (f = sin 3t: |f''| <= 9).
TEST(DelayLine, FractionalDelayIsTheLinearInterpolant) {
  const DelayLine d = filled(1000, 2000);
  for (double tau : {0.0004, 0.0805, 0.12345, 0.5}) {
    const double t = 1.0 - tau;
    const State got = d.readAt(t, dt, Interpolation::Linear);
    EXPECT_NEAR(got[1], 2.0 * t - 1.0, 1e-12) << "linear component, tau " << tau;
    EXPECT_NEAR(got[0], std::sin(3.0 * t), dt * dt / 8 * 9 + 1e-15) << "tau " << tau;
  }
}

// Hold: the latest sample not later than t - tau.
TEST(DelayLine, HoldReadsTheLatestSampleNotLater) {
  const DelayLine d = filled(1000, 2000);
  const State got = d.readAt(1.0 - 0.0805, dt, Interpolation::Hold);
  const State want = sampleOf(0.919);  // t - tau = 0.9195 -> sample at 0.919
  EXPECT_EQ(got[0], want[0]);
  EXPECT_EQ(got[1], want[1]);
}

// Before t = 0 the history equals the initial state.
TEST(DelayLine, HistoryBeforeStartIsTheInitialState) {
  DelayLine d(2, 100);
  State init(2);
  init << 0.25, -0.5;
  d.reset(init);
  d.push(init);
  State later(2);
  later << 1.0, 1.0;
  d.push(later);  // t = dt
  const State got = d.readStepsAgo(30.5, Interpolation::Linear);
  EXPECT_EQ(got[0], 0.25);
  EXPECT_EQ(got[1], -0.5);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
