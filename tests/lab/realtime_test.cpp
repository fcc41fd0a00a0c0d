// The real-time loop's pieces with scripted clocks: fixed-step scheduling with bounded
// catch-up and re-sync, pausing, frame pacing without vsync, dropped-frame counting, the
// software-latency estimate.

#include <gtest/gtest.h>

#include <cstdint>

#include "lab/realtime/frame_pacer.h"
#include "lab/realtime/frame_stats.h"
#include "lab/realtime/input_latency.h"
#include "lab/realtime/step_scheduler.h"

namespace balance::lab {
namespace {
namespace BALANCE_UNITY_ID {

constexpr std::int64_t kMs = 1'000'000;

TEST(StepScheduler, RunsExactlyTheStepsWhoseIntervalHasPassed) {
  StepScheduler s(1e-3);
  const std::int64_t t0 = 5'000 * kMs;
  s.start(t0);
  std::int64_t done = 0;
  EXPECT_EQ(s.due(t0, done), 0);
  EXPECT_EQ(s.due(t0 + kMs - 1, done), 0);  // step 0 ends at t0 + 1 ms
  done += s.due(t0 + kMs, done);
  EXPECT_EQ(done, 1);
  // A 60 Hz frame later: 16.666 ms -> 16 whole steps in total.
  done += s.due(t0 + 16'666'667, done);
  EXPECT_EQ(done, 16);
  // The newest state is never ahead of the wall clock; the input of step k is sampled at
  // its start.
  EXPECT_LE(static_cast<double>(done) * 1e-3, s.simTimeAt(t0 + 16'666'667));
  EXPECT_EQ(s.wallTimeOfStep(16), t0 + 16 * kMs);
  // Over 10 s of 60 Hz frames every step runs exactly once.
  for (int f = 2; f <= 600; ++f) done += s.due(t0 + f * 16'666'667LL, done);
  EXPECT_EQ(done, 10'000);
  EXPECT_EQ(s.resyncs(), 0);
}

TEST(StepScheduler, CatchUpIsBoundedPerFrame) {
  StepScheduler s(1e-3);
  s.start(0);
  std::int64_t done = 0;
  // A 120 ms hiccup: at most 50 ms of sim time per frame, the rest over the next frames.
  const int first = s.due(120 * kMs, done);
  EXPECT_EQ(first, static_cast<int>(kMaxCatchUpSeconds / 1e-3));
  done += first;
  done += s.due(121 * kMs, done);
  EXPECT_EQ(done, 100);
  done += s.due(122 * kMs, done);
  EXPECT_EQ(done, 122);
  EXPECT_EQ(s.resyncs(), 0);
}

TEST(StepScheduler, ResyncsAfterAStallInsteadOfRacing) {
  StepScheduler s(1e-3);
  s.start(0);
  std::int64_t done = 0;
  done += s.due(10 * kMs, done);
  EXPECT_EQ(done, 10);
  // A 2 s stall: 50 ms are run, the remaining 1.94 s are forgiven, not raced through.
  done += s.due(2'000 * kMs, done);
  EXPECT_EQ(done, 60);
  EXPECT_EQ(s.resyncs(), 1);
  EXPECT_NEAR(s.lostSeconds(), 1.94, 1e-9);
  // From then on the sim runs in step with the wall clock again.
  done += s.due(2'010 * kMs, done);
  EXPECT_EQ(done, 70);
  // The steps run after the stall map to the newest wall times (the lost time is skipped);
  // the ones before keep theirs.
  EXPECT_EQ(s.wallTimeOfStep(9), 9 * kMs);
  EXPECT_EQ(s.wallTimeOfStep(59), 2'000 * kMs - kMs);
  EXPECT_LE(s.wallTimeOfStep(69), 2'010 * kMs);
}

TEST(StepScheduler, PausedWallTimeIsNotSimTime) {
  StepScheduler s(1e-3);
  s.start(0);
  std::int64_t done = 0;
  for (int f = 1; f <= 10; ++f) done += s.due(f * 10 * kMs, done);
  EXPECT_EQ(done, 100);
  s.pause(100 * kMs);
  EXPECT_EQ(s.due(5'000 * kMs, done), 0);
  EXPECT_NEAR(s.simTimeAt(5'000 * kMs), 0.1, 1e-12);
  s.resume(5'000 * kMs, done);
  done += s.due(5'020 * kMs, done);
  EXPECT_EQ(done, 120);
  EXPECT_EQ(s.resyncs(), 0);
  // Steps before the pause keep their wall times; those after are shifted by the pause.
  EXPECT_EQ(s.wallTimeOfStep(99), 99 * kMs);
  EXPECT_EQ(s.wallTimeOfStep(100), 5'000 * kMs);
}

TEST(FramePacer, AbsoluteScheduleDoesNotDrift) {
  FramePacer p(16'666'667);
  std::int64_t now = 1'000 * kMs;
  std::int64_t d = p.nextDeadline(now);
  EXPECT_EQ(d, now);
  // Each frame's work takes 3 ms and the wake-up is 0.2 ms late: deadlines stay on the grid.
  for (int i = 1; i <= 100; ++i) {
    now = d + 200'000 + 3 * kMs;
    d = p.nextDeadline(now);
    EXPECT_EQ(d, 1'000 * kMs + i * 16'666'667LL);
  }
  EXPECT_EQ(p.restarts(), 0);
}

TEST(FramePacer, RestartsAfterAStall) {
  FramePacer p(10 * kMs);
  EXPECT_EQ(p.nextDeadline(0), 0);
  EXPECT_EQ(p.nextDeadline(5 * kMs), 10 * kMs);
  // 100 ms late: the next frame is released now, not ten frames in a burst.
  EXPECT_EQ(p.nextDeadline(110 * kMs), 110 * kMs);
  EXPECT_EQ(p.restarts(), 1);
  EXPECT_EQ(p.nextDeadline(112 * kMs), 120 * kMs);
}

TEST(FrameStats, DroppedIsAnIntervalOverOneAndAHalfPeriods) {
  FrameStats s(0.010);
  std::int64_t t = 0;
  s.add(t, 1 * kMs);
  for (std::int64_t interval :
       std::initializer_list<std::int64_t>{10 * kMs, 14'900'000, 15'100'000, 10 * kMs, 30 * kMs}) {
    t += interval;
    s.add(t, 2 * kMs);
  }
  EXPECT_EQ(s.frames(), 6);
  EXPECT_EQ(s.dropped(), 2);  // 15.1 ms and 30 ms; 14.9 ms is not
  const FrameSummary sum = s.summary();
  EXPECT_NEAR(sum.interval_ms.max, 30.0, 1e-4);
  EXPECT_NEAR(sum.interval_ms.min, 10.0, 1e-4);
  EXPECT_NEAR(sum.interval_ms.p50, 14.9, 1e-4);  // nearest rank: 3rd of 5
  EXPECT_NEAR(sum.interval_ms.mean, 80.0 / 5, 1e-4);
  EXPECT_NEAR(sum.cpu_ms.max, 2.0, 1e-6);
}

// One sample per frame with new input: from its oldest event to the frame's presentation;
// frames without new input add nothing.
TEST(InputLatency, OldestEventOfAFrameToItsPresentation) {
  InputLatency l;
  l.presented(5 * kMs);  // no input yet
  EXPECT_EQ(l.samples(), 0);
  l.arrived(10 * kMs);
  l.arrived(8 * kMs);  // stamped earlier, drained in the same frame (out of order)
  l.arrived(12 * kMs);
  l.presented(20 * kMs);  // 20 - 8
  l.presented(36 * kMs);  // nothing new
  l.arrived(37 * kMs);
  l.presented(53 * kMs);  // 53 - 37
  ASSERT_EQ(l.samples(), 2);
  EXPECT_FLOAT_EQ(l.latenciesMs()[0], 12.0f);
  EXPECT_FLOAT_EQ(l.latenciesMs()[1], 16.0f);
  const Distribution d = l.summary();
  EXPECT_DOUBLE_EQ(d.p50, 12.0);
  EXPECT_DOUBLE_EQ(d.max, 16.0);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::lab
