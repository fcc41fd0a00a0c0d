// The model subject balancing each paper's plant, with gains taken from the theory.
//
// Gains are designed by placing a real characteristic root of maximal multiplicity
// (sim/analysis/multiple_root.h): with m gains that make the delayed term an arbitrary
// polynomial of degree < m, the root s of multiplicity m+1 solving h^(m)(s) = 0 is the
// fastest decay the delay allows. Stability is then certified independently by counting
// right-half-plane roots with the argument principle (sim/analysis/root_count.h), and the
// nonlinear simulator must agree: balance where theory says stable, fall where it says
// unstable.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/analysis/characteristic.h"
#include "sim/analysis/multiple_root.h"
#include "sim/analysis/root_count.h"
#include "sim/plant_registry.h"
#include "sim/simulation.h"
#include "sim/trial_config.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81;

struct Outcome {
  bool fell;
  double t;  // failure time or duration
  State final_state;
};

Outcome run(std::shared_ptr<const Plant> plant, Actuation a, const Gains& gains, double tau,
            const State& init, double duration, DelayKernel kernel = {}) {
  SimulationSpec spec;
  spec.actuation = a;
  spec.initial = init;
  SubjectModelSpec m;
  m.gains = gains;
  m.reaction_delay = tau;
  m.kernel = kernel;
  spec.model = m;
  Simulation s(plant, spec);
  const auto steps = static_cast<long>(std::llround(duration / spec.dt));
  for (long k = 0; k < steps && !s.failure(); ++k) s.stepModel();
  return {s.failure() != nullptr, s.failure() ? s.failureTime() : s.time(), s.state()};
}

int unstableRoots(const Characteristic& ch, const Gains& k, double tau, DelayKernel kernel = {}) {
  const auto c = countUnstableRoots(ch, k, kernel, tau);
  EXPECT_TRUE(c.has_value());
  EXPECT_FALSE(c->on_axis);
  return c ? c->unstable : -1;
}

// Under torque control with gains k: from `init` the plant settles (every state below 1e-6
// after 20 s) at tau_ok, and at tau_bad, where theory finds an unstable root, it falls
// within 60 s.
void expectSettlesThenFalls(std::shared_ptr<const Plant> plant, const Characteristic& ch,
                            const Gains& k, double tau_ok, double tau_bad, const State& init) {
  const Outcome ok = run(plant, Actuation::Effort, k, tau_ok, init, 20.0);
  EXPECT_FALSE(ok.fell) << "fell at " << ok.t;
  EXPECT_LT(ok.final_state.cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(unstableRoots(ch, k, tau_bad), 0);
  EXPECT_TRUE(run(plant, Actuation::Effort, k, tau_bad, init, 60.0).fell);
}

// Model 1.1.2 at tau = 1 s. Two gains, P0 = lambda^2: the triple root solves
// (z^2 + 4z + 2) = 0, z = s tau, so s = -(2 - sqrt 2)/tau for every tau: the model is
// stabilizable whatever the delay (paper 000 sec. 3.1). The design has Px, Dx > 0 and no
// crossing of the D-curve of eq. 5 before tau = 1 (no unstable root), so it is inside the
// stable region that eq. 4-5 bound.
TEST(ClosedLoop, BallAngleControlBalancesWithOneSecondDelay) {
  const auto plant = makePlant(PlantKind::BallBeam);
  const auto ch = characteristic(*plant, Actuation::Position).reduced({"Px", "Dx"});
  const auto d = maximalMultiplicityDesign(ch, 1.0);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->s, -(2 - std::sqrt(2.0)), 1e-9);
  EXPECT_GT(d->gains.P[0], 0.0);
  EXPECT_GT(d->gains.D[0], 0.0);
  EXPECT_EQ(unstableRoots(ch, d->gains, 1.0), 0);
  State init = State::Zero(4);
  init[0] = 0.1;
  const Outcome ok = run(plant, Actuation::Position, d->gains, 1.0, init, 60.0);
  EXPECT_FALSE(ok.fell) << "fell at " << ok.t;
  EXPECT_LT(std::abs(ok.final_state[0]), 1e-4);  // decays like e^(-0.59 t)
  // The same gains at tau = 3 s: theory counts unstable roots, and the ball falls off.
  EXPECT_GT(unstableRoots(ch, d->gains, 3.0), 0);
  const Outcome bad = run(plant, Actuation::Position, d->gains, 3.0, init, 120.0);
  EXPECT_TRUE(bad.fell);
}

// Model 1.4.2 at tau = 0.08 s (paper 000 Fig. 9's delay), four gains: a quintuple root.
TEST(ClosedLoop, BallTorqueControlBalancesAt80ms) {
  const auto plant = makePlant(PlantKind::BallBeam);
  const auto ch = characteristic(*plant, Actuation::Effort).reduced({"Px", "Ppsi", "Dx", "Dpsi"});
  ASSERT_EQ(multipleRootObstacle(ch), "");
  const auto d = maximalMultiplicityDesign(ch, 0.08);
  ASSERT_TRUE(d.has_value());
  EXPECT_LT(d->s, -3.0);
  EXPECT_EQ(unstableRoots(ch, d->gains, 0.08), 0);
  State init = State::Zero(4);
  init[0] = 0.1;
  // Twice the delay: unstable in theory and in the simulator.
  expectSettlesThenFalls(plant, ch, d->gains, 0.08, 0.16, init);
}

// Model 2.4.2 at tau = 0.01 s (paper 000 Fig. 14's delay), six gains. The optimal 7-fold
// root there (s = -22.3 1/s) needs gains of order 1e4 and is too fragile for a 1 kHz
// simulation (a 7-fold root splits like the 7th root of any perturbation, and the zero-order
// hold of each physics step is one); instead a 6-fold root is placed at s = -2 1/s: moderate
// gains, certified stable by counting roots.
TEST(ClosedLoop, PendulumCartTorqueControlBalancesAt10ms) {
  const auto plant = makePlant(PlantKind::PendulumCartBeam);
  const auto ch = characteristic(*plant, Actuation::Effort)
                      .reduced({"Px", "Ppsi", "Pphi", "Dx", "Dpsi", "Dphi"});
  ASSERT_EQ(multipleRootObstacle(ch), "");
  const auto d = multipleRootDesignAt(ch, 0.01, -2.0);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(unstableRoots(ch, d->gains, 0.01), 0);
  State init = State::Zero(6);
  init[2] = 0.01;  // pendulum tilted by 10 mrad
  expectSettlesThenFalls(plant, ch, d->gains, 0.01, 0.15, init);
}

// The stick (paper 001, discrete delay): tau_crit = sqrt(l / (3 g)) (eq. 5.1). Below it the
// triple-root design balances; above it theory finds an unstable root for every gain pair
// of a grid spanning the stable region at smaller delays (and the triple root itself is
// positive), and the simulated stick falls for each of them.
TEST(ClosedLoop, StickBalancesBelowTheCriticalDelayAndFallsAbove) {
  const double l = 0.3, m = 0.1;
  const double tau_crit = std::sqrt(l / (3 * g));
  const auto plant = makePlant(PlantKind::StickCart);
  const auto ch = characteristic(*plant, Actuation::Effort).reduced({"P", "D"});
  const auto zero = multipleRootAtZeroDelays(ch);
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_NEAR(zero[0], tau_crit, 1e-12 * tau_crit);

  State init = State::Zero(4);
  init[1] = 0.01;
  const double below = 0.9 * tau_crit;
  const auto d = maximalMultiplicityDesign(ch, below);
  ASSERT_TRUE(d.has_value());
  EXPECT_LT(d->s, 0.0);
  EXPECT_EQ(unstableRoots(ch, d->gains, below), 0);
  const Outcome ok = run(plant, Actuation::Effort, d->gains, below, init, 30.0);
  EXPECT_FALSE(ok.fell) << "fell at " << ok.t;

  const double above = 1.1 * tau_crit;
  const auto dd = maximalMultiplicityDesign(ch, above);
  ASSERT_TRUE(dd.has_value());
  EXPECT_GT(dd->s, 0.0);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      Gains k;
      k.P[1] = m * g * (1.05 + 0.25 * i);  // P > m g is necessary (eq. 3.2)
      k.D[1] = 0.02 + 0.03 * j;
      ASSERT_GT(unstableRoots(ch, k, above), 0) << "P " << k.P[1] << " D " << k.D[1];
      const Outcome o = run(plant, Actuation::Effort, k, above, init, 30.0);
      EXPECT_TRUE(o.fell) << "P " << k.P[1] << " D " << k.D[1];
    }
  }
}

// The gamma kernel (paper 001 eq. 2.3) and the discrete delay: as n grows the closed loop
// approaches the discrete-delay one (eq. 2.4). Gains: a double root at half the optimal
// decay rate (a triple root would be needlessly sensitive to the kernel's shape).
TEST(ClosedLoop, GammaKernelApproachesTheDiscreteDelay) {
  const auto plant = makePlant(PlantKind::StickCart);
  const auto ch = characteristic(*plant, Actuation::Effort).reduced({"P", "D"});
  const double tau = 0.06;
  const auto best = maximalMultiplicityDesign(ch, tau);
  ASSERT_TRUE(best.has_value());
  const auto d = multipleRootDesignAt(ch, tau, 0.5 * best->s);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(unstableRoots(ch, d->gains, tau), 0);
  State init = State::Zero(4);
  init[1] = 0.01;
  const Outcome discrete = run(plant, Actuation::Effort, d->gains, tau, init, 1.0);
  double prev_err = 1e9, first_err = 0;
  for (int n : {2, 8, 32, 60}) {
    const Outcome o = run(plant, Actuation::Effort, d->gains, tau, init, 1.0,
                          DelayKernel{DelayKernel::Kind::Gamma, n});
    const double err = (o.final_state - discrete.final_state).cwiseAbs().maxCoeff();
    EXPECT_LT(err, prev_err) << "n " << n;
    if (n == 2) first_err = err;
    prev_err = err;
  }
  // The kernel's spread shrinks like tau / sqrt(n) and its mean moves like tau / n.
  EXPECT_LT(prev_err, first_err / 10);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
