// The following view's camera (ui/follow_camera.h): the exact solution of the critically
// damped follower a'' = w^2 (x - a) - 2 w a', checked against its closed forms and against
// an independent RK4 integration over the displayed history; and a pure function of that
// history: the same aim however often, however late and in whatever order it is asked,
// and nothing from after the frame's time. No GL here.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/plant_registry.h"
#include "sim/simulation.h"
#include "ui/follow_camera.h"

namespace balance::ui {
namespace {
namespace BALANCE_UNITY_ID {

TEST(FollowStep, AUnitStepIsFollowedWithoutOvershoot) {
  // At rest at 0, the input 1 from t = 0: a(t) = 1 - (1 + w t) e^(-w t), a'(t) = w^2 t e^(-w t).
  const double w = 1.7;
  for (double t : {0.01, 0.3, 1.0, 2.5, 8.0}) {
    const FollowerState s = followStep({0.0, 0.0}, w, t, 1.0, 0.0);
    EXPECT_NEAR(s.a, 1.0 - (1.0 + w * t) * std::exp(-w * t), 1e-14) << t;
    EXPECT_NEAR(s.v, w * w * t * std::exp(-w * t), 1e-14) << t;
    EXPECT_LT(s.a, 1.0);
  }
}

TEST(FollowStep, ARampIsFollowedWith2VOverWOfLag) {
  // At rest at 0, the input v t: a(t) = v (t - 2/w + (t + 2/w) e^(-w t)) -> v t - 2 v / w.
  const double w = 1.5, v = 0.3;
  for (double t : {0.2, 1.0, 4.0}) {
    const FollowerState s = followStep({0.0, 0.0}, w, t, 0.0, v);
    EXPECT_NEAR(s.a, v * (t - 2 / w + (t + 2 / w) * std::exp(-w * t)), 1e-14) << t;
  }
  EXPECT_NEAR(followStep({0.0, 0.0}, w, 40.0, 0.0, v).a, v * 40.0 - 2 * v / w, 1e-12);
  // w = 0: no camera motion of its own; it coasts at its speed.
  const FollowerState c = followStep({1.0, 0.5}, 0.0, 2.0, 9.0, 3.0);
  EXPECT_EQ(c.a, 2.0);
  EXPECT_EQ(c.v, 0.5);
}

TEST(FollowStep, TwoStepsAreOneStep) {
  // The solution is exact, so it composes: h1 then h2 (the input continued) = h1 + h2.
  const FollowerState s0{0.4, -0.7};
  const double w = 2.2, x0 = 1.3, slope = -0.45, h1 = 0.0137, h2 = 0.31;
  const FollowerState a =
      followStep(followStep(s0, w, h1, x0, slope), w, h2, x0 + slope * h1, slope);
  const FollowerState b = followStep(s0, w, h1 + h2, x0, slope);
  EXPECT_NEAR(a.a, b.a, 1e-14);
  EXPECT_NEAR(a.v, b.v, 1e-14);
}

// The stick's base driven at a drifting, oscillating speed (velocity actuation: x' = u),
// shown with a visual delay that is not a whole number of steps.
constexpr double kRate = 1.5;  // rad/s
double input(double t) {
  return 0.3 + 0.5 * std::sin(3.0 * t);  // m/s
}

sim::Simulation makeTrial(double delay, sim::Interpolation interp, double x0 = 0.7) {
  sim::SimulationSpec spec;
  spec.actuation = sim::Actuation::Velocity;
  spec.visual_delay = delay;
  spec.visual_interpolation = interp;
  spec.initial = sim::State::Zero(4);
  spec.initial[0] = x0;
  return sim::Simulation(sim::makePlant(sim::PlantKind::StickCart, {{"l", 1.0}}), spec);
}

void stepTo(sim::Simulation& s, double t) {
  while (s.time() < t - 1e-12) s.step(input(s.time()));
}

// The aim equals eq. (1) integrated by RK4 (a tenth of a physics step) over the displayed
// base position itself, read from Simulation::shownAt, within 1e-9 m; and it stays
// within the exact bound 2 max|x'| / w of the displayed base (the error's step response
// (1 + w t) e^(-w t) is positive with integral 2 / w). The reference runs in plant time
// u = t - delay, where the display's samples are a step apart (a held display jumps at the
// steps).
void expectTheFilterOfTheDisplayedHistory(sim::Interpolation interp) {
  const double delay = 0.0305;
  sim::Simulation s = makeTrial(delay, interp);
  FollowCamera camera(s, kRate);
  const double dt = s.dt();
  const double h = dt / 10;
  double a = 0.7, v = 0.0;  // at rest at the initial position
  double worst = 0;
  for (int k = 0; k * dt < 6.0 - 1e-12; ++k) {
    stepTo(s, (k + 1) * dt);
    // The displayed base over plant time [k dt, (k+1) dt]; a held one is constant there.
    const double mid = (k + 0.5) * dt;
    const auto shown = [&](double u) {
      return s.shownAt((interp == sim::Interpolation::Hold ? mid : u) + delay).state[0];
    };
    const auto f = [&](double u, double aa, double vv, double& da, double& dv) {
      da = vv;
      dv = kRate * kRate * (shown(u) - aa) - 2 * kRate * vv;
    };
    for (int i = 0; i < 10; ++i) {
      const double u = k * dt + i * h;
      double a1, v1, a2, v2, a3, v3, a4, v4;
      f(u, a, v, a1, v1);
      f(u + h / 2, a + h / 2 * a1, v + h / 2 * v1, a2, v2);
      f(u + h / 2, a + h / 2 * a2, v + h / 2 * v2, a3, v3);
      f(u + h, a + h * a3, v + h * v3, a4, v4);
      a += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      v += h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    }
    const double t = (k + 1) * dt + delay;  // the display time that shows plant time (k+1) dt
    const double aim = camera.aimAt(s, t).x;
    ASSERT_NEAR(aim, a, 1e-9) << "t = " << t;
    worst = std::max(worst, std::abs(s.shownAt(t).state[0] - aim));
  }
  EXPECT_LE(worst, 2 * 0.8 / kRate);
  EXPECT_GT(worst, 0.2);  // it does lag: the bound is not vacuous here
}

TEST(FollowCamera, IsTheCriticallyDampedFilterOfTheDisplayedBase) {
  expectTheFilterOfTheDisplayedHistory(sim::Interpolation::Linear);
}

TEST(FollowCamera, FollowsAHeldDisplayToo) {
  expectTheFilterOfTheDisplayedHistory(sim::Interpolation::Hold);
}

TEST(FollowCamera, TheAimDependsOnTheFrameTimeNotOnWhenItIsAsked) {
  // The frame renderer asks after every step, at the step's time; the real-time loop every
  // ~17 steps at a predicted present time; `render --db` at 0.5 fps. Same frame time, same
  // aim, to the bit.
  const double delay = 0.0305;
  std::vector<double> frames;
  for (double t = 0.0; t < 4.0; t += 0.0167) frames.push_back(t);
  std::vector<double> every_step, late, frames_only;
  {
    sim::Simulation s = makeTrial(delay, sim::Interpolation::Linear);
    FollowCamera c(s, kRate);
    std::size_t f = 0;
    while (f < frames.size()) {
      s.step(input(s.time()));
      (void)c.aimAt(s, s.time());
      while (f < frames.size() && frames[f] <= s.time())
        every_step.push_back(c.aimAt(s, frames[f++]).x);
    }
  }
  {
    // Asked as late as the history allows: a frame at t shows the plant at t - delay, so
    // the simulation may be up to `delay` ahead of t; here 0.2 s ahead, in batches.
    sim::Simulation s = makeTrial(delay, sim::Interpolation::Linear);
    FollowCamera c(s, kRate);
    for (double t : frames) {
      stepTo(s, t + 0.2);
      late.push_back(c.aimAt(s, t).x);
    }
  }
  {
    sim::Simulation s = makeTrial(delay, sim::Interpolation::Linear);
    FollowCamera c(s, kRate);
    for (double t : frames) {
      stepTo(s, t);
      frames_only.push_back(c.aimAt(s, t).x);
    }
  }
  ASSERT_EQ(every_step.size(), frames.size());
  EXPECT_EQ(every_step, late);
  EXPECT_EQ(every_step, frames_only);
  // Until the first displayed motion (t <= delay) the aim is the initial position.
  EXPECT_EQ(every_step[0], 0.7);
  EXPECT_EQ(every_step[1], 0.7);
  EXPECT_GT(every_step.back(), 0.7 + 0.5);  // and it has followed the drift
}

TEST(FollowCamera, NothingFromAfterTheFrameTime) {
  // Two trials with the same input up to 2 s and different after: the aims of frames up to
  // 2 s + delay (which show the plant up to 2 s) are equal, to the bit.
  const double delay = 0.05;
  sim::Simulation a = makeTrial(delay, sim::Interpolation::Linear);
  sim::Simulation b = makeTrial(delay, sim::Interpolation::Linear);
  FollowCamera ca(a, kRate), cb(b, kRate);
  while (a.time() < 2.3) {
    const double t = a.time();
    a.step(input(t));
    b.step(t < 2.0 - 1e-12 ? input(t) : -1.0);
    (void)ca.aimAt(a, a.time());  // asked every step, as the frame renderer does
    (void)cb.aimAt(b, b.time());
    for (double f : {a.time() - 0.2, a.time() - 0.3}) {
      if (f <= 2.0 + delay && f >= 0) {
        ASSERT_EQ(ca.aimAt(a, f).x, cb.aimAt(b, f).x) << f;
      }
    }
  }
  EXPECT_NE(ca.aimAt(a, 2.3).x, cb.aimAt(b, 2.3).x);
}

TEST(FollowCamera, MisuseIsALogicError) {
  sim::Simulation s = makeTrial(0.05, sim::Interpolation::Linear);
  FollowCamera c(s, kRate);
  stepTo(s, 0.2);
  (void)c.aimAt(s, 0.2);
  // No state from the future: the history holds the plant up to s.time().
  EXPECT_THROW((void)c.aimAt(s, 0.2 + 0.05 + 0.01), std::logic_error);
  // Steps left unread for longer than the simulation's history is sure to hold.
  stepTo(s, 0.2 + FollowCamera::kMaxReadGapSeconds + 0.05);
  EXPECT_THROW((void)c.aimAt(s, s.time()), std::logic_error);
  // Another trial (back at step 1) needs a new camera.
  sim::Simulation other = makeTrial(0.05, sim::Interpolation::Linear);
  stepTo(other, 0.1);
  FollowCamera d(other, kRate);
  (void)d.aimAt(other, other.time());
  sim::Simulation fresh = makeTrial(0.05, sim::Interpolation::Linear);
  fresh.step(0.0);
  EXPECT_THROW((void)d.aimAt(fresh, fresh.time()), std::logic_error);
  // And a trial with another visual delay is not this camera's.
  sim::Simulation slower = makeTrial(0.08, sim::Interpolation::Linear);
  EXPECT_THROW((void)d.aimAt(slower, 0.0), std::logic_error);
  EXPECT_THROW(FollowCamera(s, -1.0), std::logic_error);
  // A fixed view's camera (rate 0) reads nothing and stays at the initial position.
  FollowCamera still(s, 0.0);
  EXPECT_EQ(still.aimAt(s, s.time()).x, 0.7);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::ui
