// Input path pieces without hardware: the timeline's "latest event not later than the step",
// SDL-to-steady timestamps, axis calibration, and mouse/keyboard mappings on SDL events.

#include <gtest/gtest.h>

#include <cmath>

#include "ui/input/axis_calibration.h"
#include "ui/input/event_clock.h"
#include "ui/input/input_timeline.h"
#include "ui/input/keyboard_input.h"
#include "ui/input/mouse_input.h"

namespace balance::ui {
namespace {
namespace BALANCE_UNITY_ID {

constexpr std::int64_t kMs = 1'000'000;

TEST(InputTimeline, ValueAtAStepIsTheLatestEventNotLaterThanIt) {
  InputTimeline tl(0.0);
  tl.push(10 * kMs, 0.5);
  tl.push(12 * kMs, -0.25);
  tl.push(12 * kMs, 0.75);  // two events in the same instant: the later one wins
  EXPECT_EQ(tl.valueAt(9 * kMs), 0.0);
  EXPECT_EQ(tl.valueAt(10 * kMs), 0.5);  // an event exactly at the step counts
  EXPECT_EQ(tl.valueAt(12 * kMs - 1), 0.5);
  EXPECT_EQ(tl.valueAt(12 * kMs), 0.75);
  EXPECT_EQ(tl.valueAt(100 * kMs), 0.75);
  tl.prune(11 * kMs);
  EXPECT_EQ(tl.valueAt(11 * kMs), 0.5);
  EXPECT_EQ(tl.valueAt(12 * kMs), 0.75);
  EXPECT_LE(tl.size(), 3u);
}

TEST(InputTimeline, OutOfOrderEventDoesNotRewriteThePast) {
  InputTimeline tl;
  tl.push(10 * kMs, 1.0);
  tl.push(5 * kMs, -1.0);
  EXPECT_EQ(tl.valueAt(7 * kMs), 0.0);
  EXPECT_EQ(tl.valueAt(10 * kMs), -1.0);
}

TEST(EventClock, EventsArePlacedNoEarlierThanTheyCanHaveHappened) {
  // SDL's ticks are within 1 ms either side of the elapsed time since its tick 0 (at steady
  // `start`); the readings below include both extremes.
  const std::int64_t start = 1'000'000'400'000;
  EventClock c;
  c.calibrate(start + 5'300'000, 5);  // floor
  c.calibrate(start + 6'999'999, 7);  // rounded up: 1 ms ahead
  c.calibrate(start + 8'000'001, 8);
  // An event stamped 8 happened before start + 9 ms (ticks can lag the truth by < 1 ms),
  // and the clock may be 1 ms early in its offset: placed at offset + 10 ms.
  const std::int64_t at = c.toSteady(8);
  EXPECT_EQ(at, start - 1 + 10 * kMs);
  EXPECT_GE(at, start + 9 * kMs);
  EXPECT_LE(at - (start + 9 * kMs), kMs);
}

TEST(EventClock, UnwrapsThe32BitStamps) {
  EventClock c;
  const std::uint64_t ticks = (1ULL << 32) + 50;  // 49.7 days after SDL_Init
  c.calibrate(static_cast<std::int64_t>(ticks) * kMs, ticks);
  EXPECT_EQ(c.toSteady(40), static_cast<std::int64_t>((1ULL << 32) + 42) * kMs);
  EXPECT_EQ(c.toSteady(0xFFFFFFF0u), static_cast<std::int64_t>(0xFFFFFFF0ULL + 2) * kMs);
}

TEST(AxisCalibration, CentreRangeDeadZoneInversion) {
  AxisCalibration c;
  c.centre = 1000;
  c.negative_range = 20000;
  c.positive_range = 30000;
  EXPECT_DOUBLE_EQ(c.normalize(1000), 0.0);
  EXPECT_DOUBLE_EQ(c.normalize(31000), 1.0);
  EXPECT_DOUBLE_EQ(c.normalize(-19000), -1.0);
  EXPECT_DOUBLE_EQ(c.normalize(16000), 0.5);
  EXPECT_DOUBLE_EQ(c.normalize(-32768), -1.0);  // clamped
  c.dead_zone = 0.1;
  EXPECT_DOUBLE_EQ(c.normalize(1000 + 2999), 0.0);
  // Continuous at the dead zone's edge and reaching 1 at full deflection.
  EXPECT_NEAR(c.normalize(1000 + 3000 + 1e-6), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.normalize(1000 + 16500), (0.55 - 0.1) / 0.9);
  EXPECT_DOUBLE_EQ(c.normalize(31000), 1.0);
  c.invert = true;
  EXPECT_DOUBLE_EQ(c.normalize(31000), -1.0);
}

TEST(AxisCalibrator, LearnsCentreAndRange) {
  AxisCalibrator cal;
  for (double r : {480.0, 520.0, 500.0}) cal.addRest(r);
  for (double r : {500.0, -28000.0, 31000.0, 10.0}) cal.addRange(r);
  const AxisCalibration c = cal.result();
  EXPECT_DOUBLE_EQ(c.centre, 500.0);
  EXPECT_DOUBLE_EQ(c.negative_range, 28500.0);
  EXPECT_DOUBLE_EQ(c.positive_range, 30500.0);
  EXPECT_DOUBLE_EQ(c.normalize(31000), 1.0);
  AxisCalibrator one_sided;
  one_sided.addRest(0);
  one_sided.addRange(100);
  EXPECT_THROW(one_sided.result(), std::runtime_error);
}

SDL_Event motion(int x, int xrel) {
  SDL_Event e{};
  e.type = SDL_MOUSEMOTION;
  e.motion.x = x;
  e.motion.xrel = xrel;
  return e;
}

TEST(MouseInput, AbsolutePositionOverASpan) {
  MouseConfig cfg;
  cfg.span_px = 400;
  MouseInput m(cfg);
  m.setWindowWidth(1000);  // centre at 500 px
  InputTimeline tl;
  std::vector<DeviceEvent> ev;
  m.handle(motion(600, 0), 1 * kMs, tl, ev);
  EXPECT_DOUBLE_EQ(tl.valueAt(1 * kMs), 0.5);
  m.handle(motion(100, 0), 2 * kMs, tl, ev);
  EXPECT_DOUBLE_EQ(tl.valueAt(2 * kMs), -1.0);  // clamped
  EXPECT_TRUE(ev.empty());
}

TEST(MouseInput, RelativeMotionAccumulates) {
  MouseConfig cfg;
  cfg.mode = MouseConfig::Mode::Relative;
  cfg.span_px = 200;
  MouseInput m(cfg);
  InputTimeline tl;
  std::vector<DeviceEvent> ev;
  m.handle(motion(0, 50), 1 * kMs, tl, ev);
  m.handle(motion(0, 25), 2 * kMs, tl, ev);
  EXPECT_DOUBLE_EQ(tl.valueAt(2 * kMs), 0.75);
  m.handle(motion(0, 500), 3 * kMs, tl, ev);
  EXPECT_DOUBLE_EQ(tl.valueAt(3 * kMs), 1.0);
  m.handle(motion(0, -100), 4 * kMs, tl, ev);
  EXPECT_DOUBLE_EQ(tl.valueAt(4 * kMs), 0.0);
}

SDL_Event key(bool down, SDL_Keycode k, bool repeat = false) {
  SDL_Event e{};
  e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
  e.key.keysym.sym = k;
  e.key.repeat = repeat ? 1 : 0;
  return e;
}

TEST(KeyboardInput, ArrowsHoldPlusMinusLevel) {
  KeyboardInput k(0.5);
  InputTimeline tl;
  std::vector<DeviceEvent> ev;
  k.handle(key(true, SDLK_RIGHT), 1 * kMs, tl, ev);
  EXPECT_DOUBLE_EQ(tl.valueAt(1 * kMs), 0.5);
  k.handle(key(true, SDLK_LEFT), 2 * kMs, tl, ev);
  EXPECT_DOUBLE_EQ(tl.valueAt(2 * kMs), 0.0);
  k.handle(key(false, SDLK_RIGHT), 3 * kMs, tl, ev);
  EXPECT_DOUBLE_EQ(tl.valueAt(3 * kMs), -0.5);
  const std::size_t n = tl.size();
  k.handle(key(true, SDLK_LEFT, true), 4 * kMs, tl, ev);  // repeat: ignored
  k.handle(key(true, SDLK_SPACE), 5 * kMs, tl, ev);       // not an input key
  EXPECT_EQ(tl.size(), n);
}

TEST(EventClock, ADelayBetweenTheTwoReadsNeverMakesEventsEarly) {
  // Readings are taken SDL first, steady second: a reader preempted in between sees a
  // larger steady - ticks, which the minimum ignores.
  const std::int64_t start = 7'000'000'000;  // SDL's tick 0 on the steady clock
  EventClock c;
  c.calibrate(start + 10 * kMs + 200'000, 10);    // prompt reading, 0.2 ms into tick 10
  c.calibrate(start + 20 * kMs + 3'000'000, 17);  // preempted for 3 ms after reading tick 17
  // An event stamped 20 ms happened before start + 21 ms.
  EXPECT_GE(c.toSteady(20), start + 21 * kMs);
  EXPECT_LE(c.toSteady(20), start + 22 * kMs + 200'000);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::ui
