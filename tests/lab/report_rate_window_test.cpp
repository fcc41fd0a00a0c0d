// Issue 18 through the real window: the same smooth axis motion, reported by SDL's virtual
// joystick at 125 Hz and at 1000 Hz (a thread sets the axis every 8 ms or every 1 ms), drives
// quickstart's ball on the see-saw under angle control in the one real-time loop, and the
// see-saw moves the same way: the largest |psi'| of the two runs within 10 % of each other and
// of the headless simulation of the same command reported every 1 ms (the bound of
// tests/sim/report_rate_test.cpp: a report interval T delays the command by T / 2 on average
// and changes no speed).
//
// What this test found: SDL 2 stamps a joystick event when SDL_JoystickUpdate reads the device,
// and the loop's once-per-frame SDL_PumpEvents was its only caller, so the hand reached the
// physics as one step per frame whatever the report rate; under the sanitizers on a loaded
// machine the largest |psi'| was 3.2-3.8 rad/s at both rates against the hand's 0.94 rad/s
// (late frames made larger steps). ui/input/joystick_poller.h now reads the joysticks every
// 0.5 ms. The papers' ideal scheme through the same window still shows what the servo
// removes: at 125 Hz each report becomes a 1 ms burst, several times the hand's speed.

#include <gtest/gtest.h>

#include <SDL.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <thread>

#include "lab/one_trial_protocol.h"
#include "lab/realtime/clock.h"
#include "lab/session_loop.h"
#include "protocols/memory_sink.h"
#include "sim/plant_registry.h"
#include "sim/simulation.h"
#include "tests/lab/loop_fixtures.h"

namespace balance::lab {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double kAmplitude = 0.5;  // of full deflection: u = 0.5 sin(2 pi t), as issue 18
constexpr double kGain = 0.3;       // rad at full deflection (quickstart.toml)
constexpr double kDeadZone = 0.02;  // quickstart.toml's
constexpr double kSeconds = 2.5;    // of motion: the ball leaves the beam after ~3.4 s

double hand(double t) {
  return kAmplitude * std::sin(2.0 * std::numbers::pi * t);
}

sim::TrialConfig quickstartBall(sim::ServoKind servo) {
  sim::TrialConfig t;
  t.plant = sim::PlantKind::BallBeam;
  t.actuation = sim::Actuation::Position;
  t.actuator.servo.kind = servo;
  t.mapping.gain = kGain;
  t.mapping.dead_zone = kDeadZone;
  t.visual_delay = 0.0;
  t.duration = 600;
  t.initial = {{"x", 0.15}};
  t.model_subject = false;
  return t;
}

// The window's trial (the ball at x = 0.15, angle control through the device mapping) as a
// headless simulation's spec.
sim::SimulationSpec headlessSpec(sim::ServoKind servo) {
  sim::SimulationSpec spec;
  spec.actuation = sim::Actuation::Position;
  spec.actuator.servo.kind = servo;
  spec.mapping.gain = kGain;
  spec.mapping.dead_zone = kDeadZone;
  sim::State x0 = sim::State::Zero(4);
  x0[0] = 0.15;
  spec.initial = x0;
  return spec;
}

// The largest |psi'| over the motion's first kSeconds in the headless simulation, the command
// reported every `report` s and held (the script's rule).
double headless(double report, sim::ServoKind servo) {
  const sim::SimulationSpec spec = headlessSpec(servo);
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam, {});
  sim::Simulation s(plant, spec);
  const int psi_dot = plant->stateIndex("psi_dot");
  double best = 0.0;
  while (s.time() < kSeconds && s.failure() == nullptr) {
    s.step(hand(std::floor(s.time() / report + 1e-9) * report));
    best = std::max(best, std::abs(s.state()[psi_dot]));
  }
  return best;
}

// The largest |psi'| over steps [first, u.size()) of the headless simulation driven by u[k].
double headlessReplay(const std::vector<double>& u, std::int64_t first, sim::ServoKind servo) {
  const sim::SimulationSpec spec = headlessSpec(servo);
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam, {});
  sim::Simulation s(plant, spec);
  const int psi_dot = plant->stateIndex("psi_dot");
  double best = 0.0;
  for (std::size_t k = 0; k < u.size() && s.failure() == nullptr; ++k) {
    // The window's record of step k holds the state at its start: compare the same states.
    if (std::int64_t(k) >= first) best = std::max(best, std::abs(s.state()[psi_dot]));
    s.step(u[k]);
  }
  return best;
}

struct WindowRun {
  double max_psi_dot = 0.0;           // rad/s over the motion's first kSeconds
  double replayed_max_psi_dot = 0.0;  // the same, headless, from the reports as they were made
  int resyncs = 0;              // scheduler re-syncs (a stalled loop): the run is not comparable
  double report_late_ms = 0.0;  // the test's reporter behind its schedule (not a device's way)
  double frame_period = 0.0;
  bool fell = false;
};

class ReportRateWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(testing::sharedXvfb().display().empty());
    joystick_.start();
  }
  void TearDown() override { joystick_.stop(); }

  // The motion reported every `report_ms` by a thread, from the trial's step 0 on.
  WindowRun run(int report_ms, sim::ServoKind servo) {
    SessionLoopOptions loop = testing::unattendedLoop("joystick");
    loop.one_trial_console = true;
    loop.close_at_end = false;
    protocols::MemorySink sink;
    // At rest when the loop opens the controller (not the last run's final value).
    // (The loop itself drops the last run's motion events still queued: found by this test,
    // whose second run began with the first run's last value.)
    testing::restJoystick(joystick_);
    SessionLoop app(oneTrialProtocol(quickstartBall(servo), "report rate"),
                    testing::anonymousSession("joystick"), sink, protocols::SessionOptions{}, loop);
    // The hand starts moving now (at rest before: the ball waits on the level beam).
    const std::int64_t t0 = steadyNowNs();
    std::atomic<bool> stop{false};
    std::int64_t late_ns = 0;  // the reporter's latest report against its schedule
    std::vector<std::pair<std::int64_t, Sint16>> reports;  // (steady ns just before, value)
    reports.reserve(20000);
    std::thread reporter([&] {
      // A device reports on time: real-time priority where allowed (root here), so that a
      // loaded machine does not bunch the reports (the replay below covers what remains).
      sched_param p{};
      p.sched_priority = 1;
      pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
      std::int64_t next = t0;
      while (!stop.load()) {
        // The hand's position at the report's time on the device's schedule: a report the
        // loaded machine lets out late is late, not larger.
        const std::int64_t now = steadyNowNs();
        const double u = hand(1e-9 * double(next - t0));
        const auto v = Sint16(std::lround(u * 32767.0));
        reports.emplace_back(now, v);
        late_ns = std::max(late_ns, now - next);
        joystick_.moveAxis(v);
        next += std::int64_t(report_ms) * 1'000'000;
        std::this_thread::sleep_until(
            std::chrono::steady_clock::time_point(std::chrono::nanoseconds(next)));
      }
    });
    // The first step sampled after the motion began, and the motion's kSeconds after it.
    std::int64_t first = -1;
    const auto steps = static_cast<std::int64_t>(std::lround(kSeconds / 1e-3));
    for (;;) {
      app.frame();
      const sim::Simulation* s = app.session().simulation();
      if (s == nullptr) continue;
      if (first < 0) {
        for (std::int64_t k = 0; k < s->stepIndex(); ++k) {
          if (app.scheduler().wallTimeOfStep(k) >= t0) {
            first = k;
            break;
          }
        }
      }
      if (s->failure() != nullptr || (first >= 0 && s->stepIndex() > first + steps)) break;
    }
    stop = true;
    reporter.join();
    const sim::Simulation& s = *app.session().simulation();
    WindowRun r;
    r.frame_period = app.framePeriodS();
    r.resyncs = app.scheduler().resyncs();
    r.report_late_ms = 1e-6 * double(late_ns);
    r.fell = s.failure() != nullptr;
    const int psi_dot = s.plant().stateIndex("psi_dot");
    const auto& samples = sink.trials.at(0).samples;
    const std::int64_t end = std::min<std::int64_t>(first + steps, samples.size());
    for (std::int64_t k = first; k < end; ++k)
      r.max_psi_dot = std::max(r.max_psi_dot, std::abs(samples[k].state[psi_dot]));
    // The same reports, headless: step k takes the latest report made by its start (its
    // wall time), as if each were stamped the instant it was made.
    std::vector<double> u(static_cast<std::size_t>(end), 0.0);
    std::size_t j = 0;
    Sint16 last = 0;
    for (std::int64_t k = 0; k < end; ++k) {
      while (j < reports.size() && reports[j].first <= app.scheduler().wallTimeOfStep(k))
        last = reports[j++].second;
      u[static_cast<std::size_t>(k)] = last / 32767.0;
    }
    r.replayed_max_psi_dot = headlessReplay(u, first, servo);
    return r;
  }

  // A run whose loop did not stall (a loaded machine can stall it, and a stall's catch-up
  // is a jump of the input that no device makes) and whose reporter kept its schedule within
  // 8 ms: the values are the schedule's, so a late thread's catch-up is at worst one step of
  // 8 ms of motion, what a 125 Hz device reports anyway (tests/sim/report_rate_test.cpp bounds
  // that); three tries.
  static bool clean(const WindowRun& r) { return r.resyncs == 0 && r.report_late_ms <= 8.0; }
  WindowRun steadyRun(int report_ms, sim::ServoKind servo) {
    WindowRun r;
    for (int attempt = 0; attempt < 3; ++attempt) {
      r = run(report_ms, servo);
      if (clean(r)) break;
      std::printf("report %d ms: %d re-syncs of a stalled loop, reporter %.1f ms late: again\n",
                  report_ms, r.resyncs, r.report_late_ms);
    }
    return r;
  }

  testing::VirtualJoystick joystick_;
};

TEST_F(ReportRateWindow, TheSameAxisMotionAt125And1000HzMovesTheSeeSawTheSameWay) {
  const WindowRun at1000 = steadyRun(1, sim::ServoKind::Hand);
  const WindowRun at125 = steadyRun(8, sim::ServoKind::Hand);
  ASSERT_EQ(at1000.resyncs, 0) << "the loop stalled in three runs: the machine is too loaded";
  ASSERT_EQ(at125.resyncs, 0) << "the loop stalled in three runs: the machine is too loaded";
  EXPECT_FALSE(at1000.fell);
  EXPECT_FALSE(at125.fell);
  const double ref = headless(1e-3, sim::ServoKind::Hand);
  std::printf(
      "hand's largest psi' %.4f rad/s; headless, reports every 1 ms: %.4f rad/s; window "
      "(frames %.2f ms): %.4f rad/s at 1000 Hz (its reports headless: %.4f), %.4f rad/s at "
      "125 Hz (its reports headless: %.4f); ratio 125/1000 Hz %.3f\n",
      kGain * kAmplitude * 2.0 * std::numbers::pi, ref, 1e3 * at1000.frame_period,
      at1000.max_psi_dot, at1000.replayed_max_psi_dot, at125.max_psi_dot,
      at125.replayed_max_psi_dot, at125.max_psi_dot / at1000.max_psi_dot);
  // The window adds nothing to the reports but their ~1 ms stamp: its see-saw moves as the
  // headless simulation of the very reports the thread made (their timing included, which a
  // loaded machine jitters).
  for (const WindowRun* r : {&at1000, &at125}) {
    EXPECT_NEAR(r->max_psi_dot, r->replayed_max_psi_dot, 0.10 * r->replayed_max_psi_dot);
  }
  // And the report rate does not matter (issue 18's bound), where the reporter made a
  // device's reports (on schedule within 8 ms).
  if (clean(at1000) && clean(at125)) {
    EXPECT_NEAR(at125.max_psi_dot, at1000.max_psi_dot, 0.10 * at1000.max_psi_dot);
  } else {
    std::printf("125 vs 1000 Hz not compared: the reporter ran %.1f / %.1f ms late\n",
                at125.report_late_ms, at1000.report_late_ms);
  }

  // The ideal scheme through the same window at 125 Hz: every report's step in one physics
  // step (headless at 8 ms: about 8 times the hand's speed).
  const WindowRun ideal = steadyRun(8, sim::ServoKind::Ideal);
  if (clean(ideal)) {
    std::printf(
        "ideal scheme through the window at 125 Hz: largest psi' %.4f rad/s (its "
        "reports headless: %.4f rad/s; every 8 ms exactly: %.4f rad/s)\n",
        ideal.max_psi_dot, ideal.replayed_max_psi_dot, headless(8e-3, sim::ServoKind::Ideal));
    EXPECT_GT(ideal.max_psi_dot, 5.0 * ref);
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::lab
