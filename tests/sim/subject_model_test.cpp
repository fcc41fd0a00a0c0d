// The model subject's coloured motor noise and output lag (sim/subject_model.h): the
// Ornstein-Uhlenbeck recursion's law (stationary standard deviation, lag-one correlation
// e^(-dt/tau)), its continuity, the lag's exact step response, and the simulator using them
// exactly as written, fixed by the seed; off by default, so existing trials do not change.

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "sim/plant_registry.h"
#include "sim/rng.h"
#include "sim/simulation.h"
#include "sim/spec_error.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

SubjectModelSpec coloured(double sd, double tau) {
  SubjectModelSpec m;
  m.motor_noise = sd;
  m.noise_tau = tau;
  return m;
}

TEST(MotorPath, ColouredNoiseHasItsStationaryLawAndNoJumps) {
  const double dt = 1e-3, tau = 0.1, sd = 0.3;
  MotorPath path(coloured(sd, tau), dt);
  Rng rng(42);
  constexpr long n = 400000;
  std::vector<double> e(n);
  for (long k = 0; k < n; ++k) e[k] = path.colouredNoise(rng.normal());
  double s2 = 0, s11 = 0, max_jump = 0;
  for (long k = 0; k < n; ++k) s2 += e[k] * e[k];
  for (long k = 1; k < n; ++k) {
    s11 += e[k] * e[k - 1];
    max_jump = std::max(max_jump, std::abs(e[k] - e[k - 1]));
  }
  const double a = std::exp(-dt / tau);
  // n (1 - a) / (1 + a) ~ 2000 independent samples: the sample sd is within ~1.6 % (1 sigma).
  EXPECT_NEAR(std::sqrt(s2 / n), sd, 0.07 * sd);
  // The lag-one correlation's sampling error is sqrt((1 - a^2) / n) ~ 2.2e-4.
  EXPECT_NEAR(s11 / s2, a, 2e-3);
  // A step moves by sd sqrt(1 - a^2) w: 6 standard deviations of that, never a white jump.
  EXPECT_LT(max_jump, 6.0 * sd * std::sqrt(1 - a * a));
}

TEST(MotorPath, OutputLagHasTheExactStepResponse) {
  SubjectModelSpec m;
  m.output_lag = 0.05;
  const double dt = 1e-3;
  MotorPath path(m, dt);
  EXPECT_EQ(path.lag(0.0), 0.0);  // at rest at the first command
  for (int k = 1; k <= 200; ++k) {
    // z_k = 1 - c^k for a unit step at k = 1, c = e^(-dt/T): the continuous lag's 1 - e^(-t/T).
    EXPECT_NEAR(path.lag(1.0), 1.0 - std::exp(-k * dt / 0.05), 1e-12) << k;
  }
}

TEST(MotorPath, RejectsBadTimeConstants) {
  SubjectModelSpec m;
  m.noise_tau = -0.1;
  EXPECT_THROW(MotorPath(m, 1e-3), SpecError);
  m.noise_tau = 0.0;
  m.output_lag = std::nan("");
  EXPECT_THROW(MotorPath(m, 1e-3), SpecError);
  SimulationSpec spec;
  spec.model = m;
  EXPECT_THROW(Simulation(makePlant(PlantKind::StickCart), spec), SpecError);
}

// A stick held by a PD law with no delay: mv_cmd minus the law is the noise, through the lag.
struct StickRun {
  std::vector<double> mv_cmd, law;
};
StickRun runStick(const SubjectModelSpec& extra, long steps) {
  SimulationSpec spec;
  SubjectModelSpec m = extra;
  m.gains.P[1] = 3.0;
  m.gains.D[1] = 0.6;
  m.seed = 9;
  spec.model = m;
  spec.initial = State::Zero(4);
  spec.initial[1] = 0.01;
  Simulation s(makePlant(PlantKind::StickCart), spec);
  StickRun r;
  for (long k = 0; k < steps; ++k) {
    const StepRecord& rec = s.stepModel();
    r.mv_cmd.push_back(rec.mv_cmd);
    r.law.push_back(3.0 * rec.displayed[1] + 0.6 * rec.displayed[3]);
  }
  return r;
}

TEST(ModelSubject, UsesTheColouredNoiseAndTheLagAsWritten) {
  SubjectModelSpec m = coloured(0.02, 0.1);
  m.output_lag = 0.04;
  m.noise_period = 0.0005;  // not a multiple of dt: unused with coloured noise
  const StickRun r = runStick(m, 3000);
  MotorPath path(m, 1e-3);
  Rng rng(9);
  for (std::size_t k = 0; k < r.mv_cmd.size(); ++k) {
    const double expected = path.lag(r.law[k] + path.colouredNoise(rng.normal()));
    ASSERT_NEAR(r.mv_cmd[k], expected, 1e-13 * (1 + std::abs(expected))) << k;
  }
  EXPECT_EQ(runStick(m, 3000).mv_cmd, r.mv_cmd);  // fixed by the seed
}

TEST(ModelSubject, HeldWhiteNoiseIsUnchanged) {
  SubjectModelSpec m;
  m.motor_noise = 0.02;
  m.noise_interpolation = Interpolation::Hold;
  const StickRun r = runStick(m, 2000);
  Rng rng(9);
  double held = 0;
  for (std::size_t k = 0; k < r.mv_cmd.size(); ++k) {
    if (k % 10 == 0) held = 0.02 * rng.normal();  // redrawn every 10 ms, held in between
    ASSERT_NEAR(r.mv_cmd[k], r.law[k] + held, 1e-13) << k;
  }
}

// The default white noise: the same draws every 10 ms, joined by straight lines (issue 18),
// so no step changes it by more than one tenth of two draws' difference.
TEST(ModelSubject, WhiteNoiseIsLinearBetweenTheDraws) {
  SubjectModelSpec m;
  m.motor_noise = 0.02;
  const StickRun r = runStick(m, 2000);
  Rng rng(9);
  double from = 0.02 * rng.normal();
  double to = 0.02 * rng.normal();
  double largest_step = 0.0, previous = from;
  for (std::size_t k = 0; k < r.mv_cmd.size(); ++k) {
    if (k > 0 && k % 10 == 0) {
      from = to;
      to = 0.02 * rng.normal();
    }
    const double e = from + (static_cast<double>(k % 10) / 10.0) * (to - from);
    ASSERT_NEAR(r.mv_cmd[k], r.law[k] + e, 1e-13) << k;
    largest_step = std::max(largest_step, std::abs(e - previous));
    previous = e;
  }
  // Held noise steps by up to ~6 sd at a redraw; this one by a tenth of that per step.
  EXPECT_LT(largest_step, 0.1 * 6.0 * 0.02);
  EXPECT_EQ(runStick(m, 2000).mv_cmd, r.mv_cmd);  // fixed by the seed
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
