// Reaction trials in the one real-time loop (lab/session_loop.h) under Xvfb: SDL's virtual
// joystick responds at known delays after each stimulus frame's presentation, and the stored
// RT is that delay.
//
// The injector waits for the loop's stimulus frame to be presented (stimulusPresentedNs(),
// the flip's steady_clock time), then sets the axis to full deflection at onset + d from a
// thread at real-time priority (as tests/lab/report_rate_window_test.cpp), recording the
// steady_clock time just before the move. The true RT is (that time - the flip); the error
// is measured RT - true RT.
//
// What bounds the error (why not 1 ms either way): the response's time is its input event's
// own time, which SDL stamps in whole milliseconds of SDL_GetTicks when the joystick poller
// (ui/input/joystick_poller.h, every 1 ms) reads the move, and ui/input/event_clock.h places
// an event stamped s ms at offset + (s + 2) ms, the latest time it can have happened (never
// before it happened: the physics must not use an input before it was made). So the stamp is
// never early, and late by the poll (< 1 ms, more if the poller's thread is late) plus up to
// 3 ms of the upper bound (1 ms tick + the 1 ms the tick count runs ahead + the offset's
// estimate). The test asserts the error in [0, kLateMs] and prints its distribution.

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
#include "tests/ui/window_fixtures.h"

namespace balance::lab {
namespace {
namespace BALANCE_UNITY_ID {

// The upper bound of the stamp (event_clock.h: up to 3 ms) plus one poll period.
constexpr double kLateMs = 4.0;
constexpr double kDelaysMs[] = {150, 250, 400};

constexpr const char* kProtocol = R"(
[study]
name = "reaction-window-test"
version = "1"

[defaults]
countdown = 0.2
rest = 0.3

[[blocks]]
name = "simple"
task = "reaction"
repetitions = 3
[blocks.reaction]
kind = "simple"
foreperiod = { distribution = "uniform", min = 0.4, max = 0.6 }
miss = 1.5
repeat_invalid = false
feedback = false
)";

TEST(ReactionWindow, MeasuredRtsAreTheInjectedDelays) {
  ASSERT_FALSE(testing::sharedXvfb().display().empty());
  testing::VirtualJoystick joystick;
  joystick.start();
  joystick.setAxis(0);
  SDL_JoystickUpdate();
  const protocols::ProtocolLoad load = protocols::parseProtocol(kProtocol, "test.toml");
  ASSERT_TRUE(load.protocol) << load.diagnostics.front().message;
  SessionLoopOptions o;
  o.input = "joystick";
  o.window.width = 480;
  o.window.height = 270;
  o.console = false;
  o.auto_start = true;
  o.close_at_end = true;
  protocols::SessionInfo info;
  info.subject = "-";
  info.input_source = "joystick";
  protocols::MemorySink sink;
  SessionLoop app(*load.protocol, info, sink, protocols::SessionOptions{}, o);

  constexpr int n = static_cast<int>(std::size(kDelaysMs));
  // Published by the loop's thread after each frame: the onset's flip and its trial.
  std::atomic<std::int64_t> onset_ns{0};
  std::atomic<int> onset_trial{-1};
  std::atomic<bool> stop{false};
  std::vector<std::int64_t> onsets(n, 0), injected(n, 0);
  std::thread injector([&] {
    sched_param p{};
    p.sched_priority = 1;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    int last_trial = -1;
    for (int i = 0; i < n && !stop.load(); ++i) {
      while (!stop.load() && onset_trial.load() == last_trial)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (stop.load()) return;
      last_trial = onset_trial.load();
      onsets[i] = onset_ns.load();
      const auto d = static_cast<std::int64_t>(kDelaysMs[i] * 1e6);
      std::this_thread::sleep_until(
          std::chrono::steady_clock::time_point(std::chrono::nanoseconds(onsets[i] + d)));
      injected[i] = steadyNowNs();
      joystick.moveAxis(32767);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // released before the next
      joystick.moveAxis(0);
    }
  });
  const std::int64_t deadline = steadyNowNs() + 30'000'000'000;
  while (app.frame() && steadyNowNs() < deadline) {
    if (const auto t = app.stimulusPresentedNs(); t && app.reactionTrialIndex() != onset_trial) {
      onset_ns = *t;
      onset_trial = app.reactionTrialIndex();
    }
  }
  stop = true;
  injector.join();
  joystick.stop();
  ASSERT_TRUE(app.session().finished());
  ASSERT_EQ(sink.trials.size(), static_cast<std::size_t>(n));

  std::vector<double> errors_ms;
  for (int i = 0; i < n; ++i) {
    const protocols::MemorySink::Trial& t = sink.trials[i];
    ASSERT_TRUE(t.result.reaction) << "trial " << i;
    const protocols::ReactionRecord& r = *t.result.reaction;
    EXPECT_EQ(r.outcome, "correct") << "trial " << i;
    // The onset is the stimulus frame's presentation, on the frames table's clock.
    ASSERT_GE(r.onset_frame, 0);
    ASSERT_LT(r.onset_frame, static_cast<std::int64_t>(t.frames.size()));
    EXPECT_NEAR(t.frames[r.onset_frame].present_s, r.onset_t, 1e-9) << "trial " << i;
    // The stimulus is drawn in the first frame predicted to be presented at or after the
    // foreperiod's end: its flip is there, give or take the prediction's error (< a frame).
    EXPECT_GT(r.onset_t, r.foreperiod - app.framePeriodS()) << "trial " << i;
    const double true_ms = 1e-6 * static_cast<double>(injected[i] - onsets[i]);
    const double err = 1e3 * r.rt - true_ms;
    errors_ms.push_back(err);
    std::printf(
        "trial %d: foreperiod %.1f ms, onset %.1f ms (frame %lld), delay %.0f ms, injected at "
        "%.3f ms, measured RT %.3f ms, error %+.3f ms\n",
        i + 1, 1e3 * r.foreperiod, 1e3 * r.onset_t, static_cast<long long>(r.onset_frame),
        kDelaysMs[i], true_ms, 1e3 * r.rt, err);
    EXPECT_GE(err, 0.0) << "trial " << i << ": the response stamped before it was made";
    EXPECT_LE(err, kLateMs) << "trial " << i;
  }
  std::sort(errors_ms.begin(), errors_ms.end());
  std::printf("RT error (measured - injected): min %+.3f ms, median %+.3f ms, max %+.3f ms\n",
              errors_ms.front(), errors_ms[errors_ms.size() / 2], errors_ms.back());
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::lab
