// The model subjects of the bundled protocols are what their comments say: the largest total
// delay (visual + reaction) at which each condition's fixed gains are stable, by bisection on
// the delay with the right-half-plane root count (sim/analysis/root_count.h), after checking
// that the stable delays form one interval starting at 0.

#include <gtest/gtest.h>

#include <cstdio>

#include "protocols/protocol_parser.h"
#include "sim/analysis/characteristic.h"
#include "sim/analysis/root_count.h"
#include "sim/gains.h"
#include "sim/plant_registry.h"
#include "sim/simulation.h"

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

Protocol bundled(const std::string& name) {
  return loadProtocolOrThrow(std::string(BALANCE_SOURCE_DIR) + "/protocols/library/" + name +
                             ".toml");
}

struct Loop {
  sim::Characteristic ch;
  sim::Gains gains;
};

Loop loopOf(const TrialSpec& s) {
  const auto plant = sim::makePlant(s.config.plant, s.config.params);
  Loop l;
  l.gains = sim::makeGains(*plant, s.config.actuation, s.config.gains);
  std::vector<std::string> active;
  for (const auto& [name, v] : sim::listGains(*plant, s.config.actuation, l.gains)) {
    if (v != 0.0) active.push_back(name);
  }
  // The loop the trial runs: with the servo of its actuator (sim/servo.h).
  l.ch = sim::characteristic(*plant, s.config.actuation, s.config.actuator.servo).reduced(active);
  return l;
}

bool stable(const Loop& l, double tau) {
  const auto c = sim::countUnstableRoots(l.ch, l.gains, sim::DelayKernel{}, tau);
  return c && c->unstable == 0 && !c->on_axis;
}

// The end of the stable interval [0, tau_max) below `limit` (limit itself if stable there).
double tauMax(const Loop& l, double limit) {
  EXPECT_TRUE(stable(l, 0.0));
  double lo = 0.0, hi = limit;
  for (int i = 1; i <= 400; ++i) {
    if (!stable(l, limit * i / 400.0)) {
      hi = limit * i / 400.0;
      break;
    }
    lo = limit * i / 400.0;
  }
  if (lo == limit) return limit;
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (stable(l, mid) ? lo : hi) = mid;
  }
  // Nothing stable again above it, up to the limit.
  for (int i = 1; i <= 100; ++i) EXPECT_FALSE(stable(l, hi + (limit - hi) * i / 100.0));
  return lo;
}

const Condition& condition(const Protocol& p, const std::string& block, const std::string& name) {
  for (const auto& b : p.blocks) {
    for (const auto& c : b.conditions) {
      if (b.name == block && c.name == name) return c;
    }
  }
  throw std::runtime_error("no condition " + name);
}

TEST(BundledModelSubjects, QuickstartBallAngleIsStableUpTo600ms) {
  const Protocol p = bundled("quickstart");
  const Loop l = loopOf(condition(p, "with delay", "delay 0.4 s").spec);
  EXPECT_DOUBLE_EQ(tauMax(l, 0.6), 0.6);
}

TEST(BundledModelSubjects, SeesawBallTorqueGainsAndTheirLimit) {
  const Protocol p = bundled("seesaw-ball");
  const Loop angle = loopOf(condition(p, "angle control", "angle 0.4 s").spec);
  EXPECT_DOUBLE_EQ(tauMax(angle, 0.6), 0.6);
  const Loop torque = loopOf(condition(p, "torque control", "torque 0.0 s").spec);
  const double t = tauMax(torque, 0.6);
  std::printf("seesaw-ball torque: stable for total delays below %.4f s\n", t);
  EXPECT_NEAR(t, 0.1851, 5e-4);
  // The model's own 0.1 s plus the imposed delays: stable only at 0 (0.1 s) of 0, 0.1, ... 0.4.
  EXPECT_TRUE(stable(torque, 0.1));
  EXPECT_FALSE(stable(torque, 0.2));
}

TEST(BundledModelSubjects, PendulumCartLimit) {
  const Protocol p = bundled("seesaw-pendulum-cart");
  const Loop l = loopOf(condition(p, "main", "delay 0.00 s").spec);
  const double t = tauMax(l, 0.3);
  std::printf("seesaw-pendulum-cart: stable for total delays below %.4f s\n", t);
  EXPECT_NEAR(t, 0.0936, 5e-4);
  // Paper 000 sec. 4 puts model 2.4.2's critical delay (over all gains) at about 0.05 s; these
  // fixed gains are stable well beyond it, and the nonlinear simulator agrees: upright for
  // 60 s at 0.09 s total delay, fallen at 0.1 s.
  TrialSpec s = condition(p, "main", "delay 0.00 s").spec;
  s.config.duration = 60.0;
  for (const double tau : {0.09, 0.10}) {
    s.config.reaction_delay = tau;
    const auto r = sim::resolve(trialConfigFor(s, 1, true));
    sim::Simulation sim(r.plant, r.spec);
    for (int k = 0; k < 60000 && sim.failure() == nullptr; ++k) sim.stepModel();
    EXPECT_EQ(sim.failure() == nullptr, tau < t) << "total delay " << tau;
  }
}

TEST(BundledModelSubjects, StickLengthLimitAt130ms) {
  const Protocol p = bundled("stick-length");
  TrialSpec s = p.blocks.at(1).conditions.at(0).spec;
  const double tau = s.config.visual_delay + s.config.reaction_delay;
  ASSERT_DOUBLE_EQ(tau, 0.13);
  // The shortest stable stick, by bisection on l (stable above it up to 3 m).
  const auto stableAt = [&](double l) {
    TrialSpec t = s;
    t.config.params = {{"l", l}};
    return stable(loopOf(t), tau);
  };
  double lo = 0.2, hi = 3.0;
  ASSERT_FALSE(stableAt(lo));
  ASSERT_TRUE(stableAt(hi));
  while (hi - lo > 1e-4) {
    const double mid = 0.5 * (lo + hi);
    (stableAt(mid) ? hi : lo) = mid;
  }
  for (int i = 0; i <= 50; ++i) EXPECT_TRUE(stableAt(hi + 1e-3 + (3.0 - hi) * i / 50.0));
  std::printf("stick-length: stable for sticks longer than %.4f m at %.2f s\n", hi, tau);
  EXPECT_NEAR(hi, 1.175, 5e-3);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
