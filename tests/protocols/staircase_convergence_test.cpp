// The staircase of stick-critical-delay.toml, run with the model subject on the stick,
// converges to what theory predicts for that subject.
//
// Theory: the model subject is a delayed PD law with fixed gains (P, D) and its own reaction
// delay tau_r; the imposed visual delay adds to it (it perceives the displayed state, tau_v
// old, another tau_r late). Its closed loop (paper 001 eq. 3.5) is stable for total delays
// tau < tau_max(P, D); so the largest imposed delay it can stand is tau_max - tau_r. tau_max
// is found by bisection on the delay with the right-half-plane root count of
// sim/analysis/root_count.h (the argument principle; the analysis engine of issue 3 is not
// merged yet), after checking on a grid that the stable delays form one interval [0,
// tau_max) and that every delay the staircase can reach above it is unstable; and checked
// against the closed-form D-curve of paper 001 eq. 3.5.
//
// What a trial's success means matters. "Upright for 30 s" (the bundled protocol, the
// criterion for people) is met above tau_max too: the Hopf bifurcation at tau_max is
// supercritical, so just beyond it the stick settles into a bounded oscillation (a stable
// limit cycle) instead of falling, and the staircase finds the delay at which that cycle
// grows past the 30 degree failure limit. With a criterion that asks for the stick to come
// to rest (|phi| <= 0.01 rad for 2 s within the 30 s), the staircase measures the linear
// stability limit itself, and agrees with theory within its final step size. Both are
// asserted; the second against a bisection of the survival boundary with the simulator.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "protocols/headless_runner.h"
#include "protocols/memory_sink.h"
#include "protocols/protocol_parser.h"
#include "sim/analysis/characteristic.h"
#include "sim/analysis/root_count.h"
#include "sim/gains.h"
#include "sim/plant_registry.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

Protocol bundled() {
  return loadProtocolOrThrow(std::string(BALANCE_SOURCE_DIR) +
                             "/protocols/library/stick-critical-delay.toml");
}

// The staircase block alone, deterministic: no initial-state jitter (the model has no noise).
Protocol staircaseOnly(const Protocol& p) {
  Protocol q = p;
  q.blocks.clear();
  for (const auto& b : p.blocks) {
    if (b.staircase) q.blocks.push_back(b);
  }
  q.blocks.at(0).conditions.at(0).spec.initial_jitter.clear();
  return q;
}

StaircaseSummary runStaircase(const Protocol& p) {
  MemorySink sink;
  SessionInfo info;
  info.subject = "model";
  info.seed = 1;
  SessionOptions o;
  o.model_subject = true;
  Session s(p, info, sink, o);
  runHeadless(s, {});
  EXPECT_EQ(s.status(), "completed");
  EXPECT_EQ(s.staircases().size(), 1u);
  return s.staircases().empty() ? StaircaseSummary{} : s.staircases().front();
}

int unstableRoots(const sim::Characteristic& ch, const sim::Gains& g, double tau) {
  const auto c = sim::countUnstableRoots(ch, g, sim::DelayKernel{}, tau);
  EXPECT_TRUE(c.has_value());
  return c ? c->unstable + (c->on_axis ? 1 : 0) : -1;
}

// Survives `duration` with this imposed delay (the simulator, as a trial runs it).
bool survives(const TrialSpec& spec, double visual_delay) {
  TrialSpec t = spec;
  t.config.visual_delay = visual_delay;
  const sim::TrialConfig c = trialConfigFor(t, 1, true);
  const auto r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  const auto steps = std::llround(c.duration / c.dt);
  for (std::int64_t k = 0; k < steps && s.failure() == nullptr; ++k) s.stepModel();
  return s.failure() == nullptr;
}

TEST(StaircaseConvergence, ModelSubjectOnTheStickFindsItsCriticalDelay) {
  const Protocol p = staircaseOnly(bundled());
  const Block& block = p.blocks.at(0);
  const StaircaseSpec& st = *block.staircase;
  ASSERT_EQ(st.parameter, "visual_delay");
  const TrialSpec& spec = block.conditions.at(0).spec;
  const double tau_r = spec.config.reaction_delay;
  const double final_step = st.steps.back();

  // Theory: tau_max of the model's fixed gains.
  const auto plant = sim::makePlant(spec.config.plant, spec.config.params);
  const sim::Gains gains = sim::makeGains(*plant, spec.config.actuation, spec.config.gains);
  const auto ch = sim::characteristic(*plant, spec.config.actuation).reduced({"P", "D"});
  ASSERT_EQ(unstableRoots(ch, gains, 0.0), 0);
  double lo = 0.0, hi = tau_r + st.max;
  ASSERT_GT(unstableRoots(ch, gains, hi), 0);
  while (hi - lo > 1e-7) {
    const double mid = 0.5 * (lo + hi);
    (unstableRoots(ch, gains, mid) == 0 ? lo : hi) = mid;
  }
  const double tau_max = lo;
  // One stable interval: stable on a grid below tau_max, unstable on one above it up to
  // the largest total delay the staircase can impose.
  for (int i = 0; i < 100; ++i) {
    const double below = tau_max * i / 100.0;
    ASSERT_EQ(unstableRoots(ch, gains, below), 0) << below;
    const double above = tau_max + 1e-4 + (tau_r + st.max - tau_max) * i / 100.0;
    ASSERT_GT(unstableRoots(ch, gains, above), 0) << above;
  }
  // A second method: the D-curve of paper 001 eq. 3.5 in closed form. At lambda = i omega,
  // (P + i D omega) e^(-i omega tau) = c (omega^2 + a) with c = m l / 6, a = 6 g / l. The
  // modulus gives c^2 w^2 + (2 c^2 a - D^2) w + c^2 a^2 - P^2 = 0 for w = omega^2, whose only
  // positive root (c a = m g < P) is the crossing frequency; the phase gives the first
  // crossing delay tau = atan2(D omega, P) / omega.
  {
    double m = 0, l = 0, g = 0;
    for (const auto& info : plant->params()) {
      if (info.name == "m") m = info.value;
      if (info.name == "l") l = info.value;
      if (info.name == "g") g = info.value;
    }
    const double c = m * l / 6.0, a = 6.0 * g / l, P = gains.P[1], D = gains.D[1];
    const double A = c * c, B = 2 * c * c * a - D * D, C = c * c * a * a - P * P;
    const double w = (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A);
    const double omega = std::sqrt(w);
    EXPECT_NEAR(tau_max, std::atan2(D * omega, P) / omega, 1e-6);
  }
  const double predicted = tau_max - tau_r;
  std::printf(
      "model subject: P = %g N/rad, D = %g N s/rad, tau_r = %g s; tau_max = %.5f s; "
      "predicted critical imposed delay %.5f s\n",
      gains.P[1], gains.D[1], tau_r, tau_max, predicted);
  EXPECT_NEAR(tau_max, 0.1193, 5e-5);  // as the protocol's comment says

  // The staircase with the "come to rest" criterion measures the linear limit.
  Protocol rest = p;
  SuccessCriterion& sc = rest.blocks[0].conditions[0].spec.success;
  sc.mode = SuccessCriterion::Mode::Hold;
  sc.hold = 2.0;
  sc.within = {{"phi", 0.01}};
  const StaircaseSummary linear = runStaircase(rest);
  std::printf(
      "staircase (|phi| <= 0.01 rad for 2 s): estimate %.5f s after %d trials, %zu reversals\n",
      linear.estimate, linear.trials, linear.reversals.size());
  ASSERT_EQ(static_cast<int>(linear.reversals.size()), st.stop_reversals);  // stopped by reversals
  EXPECT_NEAR(linear.estimate, predicted, final_step);

  // The bundled criterion, upright for 30 s: the staircase finds the survival boundary,
  // which lies well above the linear limit (the supercritical Hopf bifurcation).
  const StaircaseSummary survival = runStaircase(p);
  double a = 0.0, b = st.max;
  ASSERT_TRUE(survives(spec, a));
  ASSERT_FALSE(survives(spec, b));
  while (b - a > 1e-4) {
    const double mid = 0.5 * (a + b);
    (survives(spec, mid) ? a : b) = mid;
  }
  std::printf("staircase (upright 30 s): estimate %.5f s; simulated survival boundary %.5f s\n",
              survival.estimate, a);
  EXPECT_NEAR(survival.estimate, a, final_step);
  EXPECT_GT(a, predicted + final_step);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
