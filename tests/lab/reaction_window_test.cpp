// Reaction trials in the one real-time loop (lab/session_loop.h) under Xvfb: SDL's virtual
// joystick responds, with its axis or its buttons, at known delays after each stimulus frame's
// presentation, and the stored RT is that delay to within 1 ms (issue 13).
//
// The injector waits for the loop's stimulus frame to be presented (stimulusPresentedNs(),
// the flip's steady_clock time), then moves the axis or presses a button at onset + d from a
// thread at real-time priority (SCHED_FIFO 1, as tests/lab/report_rate_window_test.cpp),
// reading steady_clock just before the move (`before`) and after it. The true RT is
// (before - the flip); the error is measured RT - true RT. The injector's own lateness
// (before - (onset + d)) does not enter the error: the true RT is taken from `before`, not
// from the schedule. It is printed with the rest.
//
// What bounds the error: a joystick event's time is the moment the joystick poller queued it
// (ui/input/joystick_stamps.h), during the first SDL_JoystickUpdate after the move; the
// update reads the device under SDL's joystick lock, which the move also takes, so that moment
// is after `before`: the error is > 0. It is later by at most one poll period (0.5 ms,
// ui/input/joystick_poller.h) plus the poller's wake-up lateness plus the update's own few
// microseconds: 1 ms holds while the poller (SCHED_FIFO) wakes within 0.5 ms of its schedule,
// which the test checks first-hand and prints (JoystickPoller::timing()).

#include <gtest/gtest.h>

#include <SDL.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <thread>
#include <vector>

#include "lab/realtime/clock.h"
#include "lab/session_loop.h"
#include "protocols/memory_sink.h"
#include "protocols/protocol_parser.h"
#include "sim/analysis/quantile.h"
#include "tests/lab/loop_fixtures.h"

namespace balance::lab {
namespace {
namespace BALANCE_UNITY_ID {

// The issue's bound: |measured - injected| <= 1 ms for every response.
constexpr double kBoundMs = 1.0;

// How one trial is answered: by the axis (full deflection, +1 or -1) or by a button (SDL's
// virtual controller: joystick button 0 = a, 1 = b, 2 = x), `delay_ms` after the onset.
// Choice trials: `side` 0 answers the stimulus's side (the axis's direction or the
// button of that side), otherwise that side whatever the stimulus (+1 right, -1 left).
struct Answer {
  enum class By { Axis, Button };
  By by = By::Axis;
  int button = 0;  // for By::Button in a simple trial
  double delay_ms = 0;
  int side = 0;
};

constexpr Answer kSimple[] = {
    {Answer::By::Axis, 0, 150},   {Answer::By::Button, 0, 250}, {Answer::By::Axis, 0, 400},
    {Answer::By::Button, 1, 180}, {Answer::By::Button, 2, 320}, {Answer::By::Axis, 0, 220},
};
constexpr Answer kChoice[] = {
    {Answer::By::Button, 0, 200},     {Answer::By::Button, 0, 350},     {Answer::By::Axis, 0, 270},
    {Answer::By::Button, 0, 230, -1}, {Answer::By::Button, 0, 300, +1}, {Answer::By::Axis, 0, 190},
};

std::string protocolText() {
  return std::string(R"([study]
name = "reaction-window-test"
version = "1"

[defaults]
countdown = 0.2
rest = 0.3
)") +
         testing::reactionBlock("simple", "simple", static_cast<int>(std::size(kSimple)), "0.4",
                                "0.6", "miss = 1.5\nrepeat_invalid = false\n") +
         testing::reactionBlock("choice", "choice", static_cast<int>(std::size(kChoice)), "0.4",
                                "0.6", "miss = 1.5\nrepeat_invalid = false\n");
}

// What the loop's thread publishes after each frame: the onset's flip, its trial, the stimulus.
struct Published {
  std::atomic<std::int64_t> onset_ns{0};
  std::atomic<int> stimulus{0};
  std::atomic<int> trial{-1};  // written last
};

struct Injection {
  std::int64_t onset_ns = 0;
  std::int64_t before_ns = 0;  // steady_clock just before the move
  std::int64_t after_ns = 0;   // and just after it
  int stimulus = 0;
  int answered = 0;  // the side answered (choice), 0 simple
};

TEST(ReactionWindow, MeasuredRtsOfAxisAndButtonsAreTheInjectedDelaysWithin1Ms) {
  ASSERT_FALSE(testing::sharedXvfb().display().empty());
  testing::VirtualJoystick joystick;
  joystick.start();
  testing::restJoystick(joystick);
  const std::string text = protocolText();
  const protocols::ProtocolLoad load = protocols::parseProtocol(text, "test.toml");
  ASSERT_TRUE(load.protocol) << load.diagnostics.front().message;
  protocols::MemorySink sink;
  SessionLoop app(*load.protocol, testing::anonymousSession("joystick"), sink,
                  protocols::SessionOptions{}, testing::unattendedLoop("joystick"));
  ASSERT_NE(app.joystickPoller(), nullptr);

  std::vector<Answer> answers(std::begin(kSimple), std::end(kSimple));
  answers.insert(answers.end(), std::begin(kChoice), std::end(kChoice));
  const int n = static_cast<int>(answers.size());
  const int n_simple = static_cast<int>(std::size(kSimple));
  Published pub;
  std::atomic<bool> stop{false};
  std::atomic<bool> injector_realtime{false};
  std::vector<Injection> inj(answers.size());
  std::thread injector([&] {
    sched_param p{};
    p.sched_priority = 1;
    injector_realtime = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    int last_trial = -1;
    for (int i = 0; i < n && !stop.load(); ++i) {
      while (!stop.load() && pub.trial.load() == last_trial)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (stop.load()) return;
      last_trial = pub.trial.load();
      Injection& k = inj[static_cast<std::size_t>(i)];
      const Answer& a = answers[static_cast<std::size_t>(i)];
      k.onset_ns = pub.onset_ns.load();
      k.stimulus = pub.stimulus.load();
      const bool choice = i >= n_simple;
      k.answered = !choice ? 0 : a.side != 0 ? a.side : k.stimulus;
      const int button = !choice ? a.button : k.answered < 0 ? 0 : 1;  // a left, b right
      const auto d = static_cast<std::int64_t>(a.delay_ms * 1e6);
      std::this_thread::sleep_until(
          std::chrono::steady_clock::time_point(std::chrono::nanoseconds(k.onset_ns + d)));
      k.before_ns = steadyNowNs();
      if (a.by == Answer::By::Axis) {
        joystick.moveAxis(k.answered < 0 ? -32768 : 32767);
      } else {
        joystick.setButton(button, true);
      }
      k.after_ns = steadyNowNs();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // released before the next
      if (a.by == Answer::By::Axis) {
        joystick.moveAxis(0);
      } else {
        joystick.setButton(button, false);
      }
    }
  });
  const std::int64_t deadline = steadyNowNs() + 60'000'000'000;
  while (app.frame() && steadyNowNs() < deadline) {
    if (const auto t = app.stimulusPresentedNs(); t && app.reactionTrialIndex() != pub.trial) {
      pub.onset_ns = *t;
      pub.stimulus = app.session().reaction() ? app.session().reaction()->plan.stimulus : 0;
      pub.trial = app.reactionTrialIndex();
    }
  }
  stop = true;
  injector.join();
  const ui::JoystickPoller::Timing poll = app.joystickPoller()->timing();
  const bool poller_realtime = app.joystickPoller()->realtime();
  const std::int64_t matched = app.joystickPoller()->stamps().matched();
  const std::int64_t unmatched = app.joystickPoller()->stamps().unmatched();
  ASSERT_TRUE(app.session().finished());
  ASSERT_EQ(sink.trials.size(), answers.size());

  std::vector<double> errors_ms, late_ms, move_us;
  for (int i = 0; i < n; ++i) {
    const protocols::MemorySink::Trial& t = sink.trials[static_cast<std::size_t>(i)];
    const Injection& k = inj[static_cast<std::size_t>(i)];
    const Answer& a = answers[static_cast<std::size_t>(i)];
    ASSERT_TRUE(t.result.reaction) << "trial " << i;
    const protocols::ReactionRecord& r = *t.result.reaction;
    // Choice: the side answered decides (a wrong button is "wrong", at its own time too).
    const bool choice = i >= n_simple;
    EXPECT_EQ(r.outcome, !choice || k.answered == k.stimulus ? "correct" : "wrong")
        << "trial " << i;
    // The onset is the stimulus frame's presentation, on the frames table's clock.
    ASSERT_GE(r.onset_frame, 0);
    ASSERT_LT(r.onset_frame, static_cast<std::int64_t>(t.frames.size()));
    EXPECT_NEAR(t.frames[static_cast<std::size_t>(r.onset_frame)].present_s, r.onset_t, 1e-9)
        << "trial " << i;
    // The stimulus is drawn in the first frame predicted to be presented at or after the
    // foreperiod's end: its flip is there, give or take the prediction's error (< a frame).
    EXPECT_GT(r.onset_t, r.foreperiod - app.framePeriodS()) << "trial " << i;
    const double true_ms = 1e-6 * static_cast<double>(k.before_ns - k.onset_ns);
    const double err = 1e3 * r.rt - true_ms;
    errors_ms.push_back(err);
    late_ms.push_back(1e-6 * static_cast<double>(k.before_ns - k.onset_ns) - a.delay_ms);
    move_us.push_back(1e-3 * static_cast<double>(k.after_ns - k.before_ns));
    std::printf(
        "trial %2d (%s, %s): onset %.1f ms (frame %lld), delay %.0f ms, injected at %.3f ms, "
        "measured RT %.3f ms, error %+.3f ms\n",
        i + 1, choice ? "choice" : "simple", a.by == Answer::By::Axis ? "axis" : "button",
        1e3 * r.onset_t, static_cast<long long>(r.onset_frame), a.delay_ms, true_ms, 1e3 * r.rt,
        err);
    EXPECT_GT(err, 0.0) << "trial " << i << ": the response stamped before it was made";
    EXPECT_LE(err, kBoundMs) << "trial " << i;
  }
  std::printf(
      "RT error (measured - injected) over %zu responses: min %+.3f ms, median %+.3f ms, "
      "p95 %+.3f ms, max %+.3f ms\n",
      errors_ms.size(), sim::quantile(errors_ms, 0), sim::quantile(errors_ms, 0.5),
      sim::quantile(errors_ms, 0.95), sim::quantile(errors_ms, 1));
  std::printf(
      "injector (%s): late against its schedule median %.3f ms, max %.3f ms; the move took "
      "max %.1f us\n",
      injector_realtime ? "SCHED_FIFO" : "normal priority", sim::quantile(late_ms, 0.5),
      sim::quantile(late_ms, 1), sim::quantile(move_us, 1));
  std::printf(
      "poller (%s, %lld us): %lld updates, %lld started > half a period late, latest %.3f ms "
      "late; joystick events by the poller's time %lld, by their SDL stamp %lld\n",
      poller_realtime ? "SCHED_FIFO" : "normal priority",
      static_cast<long long>(app.joystickPoller()->period().count()),
      static_cast<long long>(poll.updates), static_cast<long long>(poll.late_over_half_period),
      1e-6 * static_cast<double>(poll.max_late_ns), static_cast<long long>(matched),
      static_cast<long long>(unmatched));
  // The responses' events carried the poller's time: each press is a controller's and a
  // joystick's event (those by their SDL stamp were queued before the poller started).
  EXPECT_GE(matched, 2 * n);
  joystick.stop();
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::lab
