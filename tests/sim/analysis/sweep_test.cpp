// sim/analysis/sweep and robustness: the sampled-data simulation sweep (paper 003 sec. 4)
// against the nonlinear simulator and linear theory, and the thinness of the stable set.

#include "sim/analysis/sweep.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/analysis/argument_count.h"
#include "sim/analysis/multiple_root.h"
#include "sim/analysis/robustness.h"
#include "sim/plant_registry.h"
#include "sim/simulation.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

struct Wheel {
  std::shared_ptr<const Plant> plant = makePlant(PlantKind::ReactionWheel);
  Gains gains(double pphi, double dphi, double dpsi = 0.2) const {
    return makeGains(*plant, Actuation::Effort, {{"pphi", pphi}, {"dphi", dphi}, {"dpsi", dpsi}});
  }
  SampledRunSpec run(double phi0, double quantum, double saturation) const {
    SampledRunSpec s;
    s.initial = State::Zero(4);
    s.initial[0] = phi0;
    s.quantum = quantum;
    s.saturation = saturation;
    return s;
  }
};

// Without quantization and saturation the sweep is linear theory: every linearly stable point
// (spectral radius < 1) survives and every clearly unstable one falls.
TEST(Sweep, LinearSweepAgreesWithTheSpectralRadius) {
  const Wheel w;
  SweepSpec s;
  s.plant = w.plant.get();
  s.fixed = w.gains(0, 0);
  s.x = {gainAxis(*w.plant, Actuation::Effort, "pphi"), 0, 150, 12};
  s.y = {gainAxis(*w.plant, Actuation::Effort, "dphi"), 0, 25, 12};
  s.run = w.run(0.01, 0.0, std::numeric_limits<double>::infinity());
  s.threads = 2;
  const SweepResult r = sweep(s);
  int stable = 0;
  for (const auto& c : r.cells) {
    const bool survived = c.cls == SweepClass::Rest || c.cls == SweepClass::Bounded;
    if (c.radius < 0.995) {
      EXPECT_TRUE(survived) << c.x << " " << c.y;
      ++stable;
    }
    if (c.radius > 1.01) {
      EXPECT_FALSE(survived) << c.x << " " << c.y;
    }
    EXPECT_NE(c.cls, SweepClass::Transient);  // linear: falls are as the linear loop predicts
  }
  EXPECT_GT(stable, 10);
}

// The nonlinear simulator (RK4 at 1 kHz, sin phi) with the same sampling, delay,
// quantization and saturation; returns the fall time or NaN.
double simulatedFall(const Wheel& w, const Gains& g, double phi0, double duration) {
  SimulationSpec spec;
  spec.actuation = Actuation::Effort;
  spec.actuator.sampling_period = 0.04;
  spec.actuator.quantum = 0.000537;
  spec.actuator.saturation = 0.0537;
  SubjectModelSpec m;
  m.gains = g;
  m.reaction_delay = 0.04;
  spec.model = m;
  spec.initial = State::Zero(4);
  spec.initial[0] = phi0;
  Simulation sim(w.plant, spec);
  const long steps = std::lround(duration / spec.dt);
  for (long k = 0; k < steps && !sim.failure(); ++k) sim.stepModel();
  return sim.failure() ? sim.failureTime() : std::numeric_limits<double>::quiet_NaN();
}

// The exact discrete map of the linearized plant against the nonlinear simulator on a few
// gain sets: the same outcome, and where both fall, fall times within 10 % (sin phi differs
// from phi by 2 % at the 20 deg limit; the fall is decided well before it).
TEST(Sweep, ExactMapMatchesTheNonlinearSimulator) {
  const Wheel w;
  for (const auto& [pp, dp] : {std::pair{79.3, 12.96}, std::pair{79.3, 5.0}, std::pair{30.0, 12.0},
                               std::pair{140.0, 12.0}}) {
    const Gains g = w.gains(pp, dp);
    const SampledRun lin =
        runSampled(*w.plant, Actuation::Effort, g, w.run(0.01, 0.000537, 0.0537));
    const double fall = simulatedFall(w, g, 0.01, 90.0);
    EXPECT_EQ(lin.fell, !std::isnan(fall)) << pp << " " << dp;
    if (lin.fell && !std::isnan(fall)) {
      EXPECT_NEAR(lin.fall_time, fall, 0.1 * fall + 0.04) << pp << " " << dp;
    }
  }
}

// Paper 003 sec. 4: the experimental point survives quantization and saturation.
TEST(Sweep, ExperimentalPointSurvivesQuantizationAndSaturation) {
  const Wheel w;
  const SampledRun r =
      runSampled(*w.plant, Actuation::Effort, w.gains(79.3, 12.96), w.run(0.01, 0.000537, 0.0537));
  EXPECT_FALSE(r.fell);
  // The quantizer's dead band (rounding toward zero) leaves a small motion, never rest.
  EXPECT_EQ(r.cls, SweepClass::Bounded);
  EXPECT_LT(r.final_amplitude, 0.1);  // the largest fed-back signal (the wheel's speed, rad/s)
  const SampledRun clean = runSampled(*w.plant, Actuation::Effort, w.gains(79.3, 12.96),
                                      w.run(0.01, 0.0, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(clean.cls, SweepClass::Rest);
}

// Near the critical delay the stable set is thin: for model 2.4.2's optimal gains the
// tolerated relative change of Px shrinks by orders of magnitude between 0.3 and 0.8 tau_crit.
TEST(Robustness, StableSetThinsTowardsTheCriticalDelay) {
  const auto p = makePlant(PlantKind::PendulumCartBeam);
  const std::vector<std::string> names{"Px", "Dx", "Ppsi", "Dpsi", "Pphi", "Dphi"};
  const auto ch = characteristic(*p, Actuation::Effort).reduced(names);
  std::vector<GainAxis> axes;
  for (const auto& n : names) axes.push_back(gainAxis(*p, Actuation::Effort, n));
  const double tau_crit = multipleRootAtZeroDelays(ch).front();
  double previous = 1.0;
  for (double f : {0.3, 0.5, 0.8}) {
    const LoopDelay d{DelayKernel{}, f * tau_crit, 0.0};
    const auto design = maximalMultiplicityDesign(ch, d);
    ASSERT_TRUE(design.has_value());
    const Robustness r = gainRobustness(
        design->gains, axes,
        [&](const Gains& g) {
          const ArgumentCount c = countRootsRightOf(closedLoop(ch, g, d));
          return c.valid && !c.on_line && c.right == 0;
        },
        8, 1);
    ASSERT_TRUE(r.stable) << f;
    const double px = std::min(-r.per_gain[0].lo, r.per_gain[0].hi);
    EXPECT_LT(px, previous / 10) << "tau / tau_crit " << f;
    previous = px;
  }
  EXPECT_LT(previous, 1e-6);  // at 0.8 tau_crit: Px to better than one part in a million
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
