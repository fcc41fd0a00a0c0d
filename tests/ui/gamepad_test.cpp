// The joystick path with SDL's real virtual joystick (SDL_JoystickAttachVirtual, SDL 2.26):
// axis events through the GameController API, calibration, the latest-event rule on event
// timestamps, button presses, the joystick poller's own event times (ui/input/
// joystick_stamps.h), and device loss and return.

#include <gtest/gtest.h>

#include <SDL.h>

#include <thread>

#include "ui/input/event_pump.h"
#include "ui/input/gamepad_input.h"
#include "ui/input/joystick_poller.h"
#include "ui/input/joystick_stamps.h"

namespace balance::ui {
namespace {
namespace BALANCE_UNITY_ID {

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

class VirtualJoystick : public ::testing::Test {
 protected:
  void SetUp() override {
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    ASSERT_EQ(SDL_Init(SDL_INIT_GAMECONTROLLER | SDL_INIT_JOYSTICK | SDL_INIT_EVENTS), 0)
        << SDL_GetError();
    attach();
  }
  void TearDown() override {
    if (joy_ != nullptr) SDL_JoystickClose(joy_);
    if (index_ >= 0) SDL_JoystickDetachVirtual(index_);
    SDL_Quit();
  }
  void attach() {
    index_ = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, 6, 15, 1);
    ASSERT_GE(index_, 0) << SDL_GetError();
    joy_ = SDL_JoystickOpen(index_);
    ASSERT_NE(joy_, nullptr) << SDL_GetError();
  }
  void detach() {
    SDL_JoystickClose(joy_);
    joy_ = nullptr;
    ASSERT_EQ(SDL_JoystickDetachVirtual(index_), 0) << SDL_GetError();
    index_ = -1;
  }
  // Virtual axis 0 is the controller's leftx in SDL's mapping for virtual controllers.
  void setAxis(Sint16 v, int axis = 0) { ASSERT_EQ(SDL_JoystickSetVirtualAxis(joy_, axis, v), 0); }
  PumpResult pump(GamepadInput& g) { return pump_.drain(&g, timeline_, events_); }

  SDL_Joystick* joy_ = nullptr;
  int index_ = -1;
  EventPump pump_;
  InputTimeline timeline_;
  std::vector<DeviceEvent> events_;
};

TEST_F(VirtualJoystick, AxisMotionBecomesCalibratedInput) {
  GamepadConfig cfg;
  cfg.calibration.dead_zone = 0.05;
  GamepadInput g(cfg);
  pump(g);
  ASSERT_EQ(g.state(), DeviceState::Connected);
  ASSERT_FALSE(events_.empty());
  EXPECT_EQ(events_.front().kind, DeviceEvent::Kind::Connected);
  setAxis(16384);
  pump(g);
  const double want = (16384.0 / 32767.0 - 0.05) / 0.95;
  EXPECT_NEAR(g.value(), want, 1e-12);
  EXPECT_NEAR(timeline_.latest(), want, 1e-12);
  setAxis(-32768);
  pump(g);
  EXPECT_DOUBLE_EQ(g.value(), -1.0);
  EXPECT_EQ(g.raw(), -32768);
}

TEST_F(VirtualJoystick, OtherAxesAndInversion) {
  GamepadConfig cfg;
  cfg.axis = "righty";
  cfg.calibration.invert = true;
  GamepadInput g(cfg);
  pump(g);
  setAxis(32767, 0);  // leftx: not ours
  pump(g);
  EXPECT_EQ(g.value(), 0.0);
  setAxis(32767, 3);  // righty
  pump(g);
  EXPECT_DOUBLE_EQ(g.value(), -1.0);
  EXPECT_THROW(GamepadInput(GamepadConfig{"sideways", {}, ""}), std::runtime_error);
}

TEST_F(VirtualJoystick, EventTimesFollowTheirTimestamps) {
  GamepadInput g({});
  pump(g);
  const std::int64_t before = nowNs();
  setAxis(8000);
  pump(g);
  const std::int64_t after = nowNs();
  // The new value holds from its event's time on: not before the axis was set (up to the
  // 1 ms stamp resolution), and no later than the end of the pump's millisecond.
  EXPECT_EQ(timeline_.valueAt(after + 2'000'000), g.value());
  EXPECT_EQ(timeline_.valueAt(before - 1'000'000), 0.0);
}

TEST_F(VirtualJoystick, ButtonPressesAreKeptWithTheirTimesReleasesAreNot) {
  GamepadInput g({});
  pump(g);
  std::vector<ButtonPress> presses;
  g.takePresses(presses);
  EXPECT_TRUE(presses.empty());
  const std::int64_t before = nowNs();
  ASSERT_EQ(SDL_JoystickSetVirtualButton(joy_, 1, 1), 0);
  pump(g);
  ASSERT_EQ(SDL_JoystickSetVirtualButton(joy_, 1, 0), 0);
  ASSERT_EQ(SDL_JoystickSetVirtualButton(joy_, 0, 1), 0);
  pump(g);
  const std::int64_t after = nowNs();
  g.takePresses(presses);
  ASSERT_EQ(presses.size(), 2u);
  // The virtual controller's buttons 0, 1 are the controller's a, b.
  EXPECT_EQ(presses[0].button, SDL_CONTROLLER_BUTTON_B);
  EXPECT_EQ(presses[1].button, SDL_CONTROLLER_BUTTON_A);
  EXPECT_LE(presses[0].t_ns, presses[1].t_ns);
  // By their SDL stamps (no poller here): not before the press, up to the stamp's 1 ms
  // resolution, and not after the pump that drained them.
  EXPECT_GE(presses[0].t_ns, before - 1'000'000);
  EXPECT_LE(presses[1].t_ns, after);
  presses.clear();
  g.takePresses(presses);
  EXPECT_TRUE(presses.empty()) << "taken twice";
  EXPECT_EQ(g.value(), 0.0) << "a button is not the axis";
}

// The poller's times: each joystick event the pump drains carries the moment the poller's
// update queued it, after the move and within a poll period plus the thread's lateness of it.
TEST_F(VirtualJoystick, ThePollersEventTimesAreAfterTheMoveAndWithinAPollOfIt) {
  GamepadInput g({});
  JoystickPoller poller;
  pump_.useJoystickStamps(&poller.stamps());
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  pump(g);
  ASSERT_EQ(g.state(), DeviceState::Connected);
  std::vector<ButtonPress> presses;
  for (int i = 0; i < 20; ++i) {
    const std::int64_t before = nowNs();
    setAxis(i % 2 == 0 ? 20000 : -20000);
    ASSERT_EQ(SDL_JoystickSetVirtualButton(joy_, 2, i % 2 == 0 ? 1 : 0), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    pump(g);
    ASSERT_FALSE(timeline_.samples().empty());
    const std::int64_t t = timeline_.samples().back().t_ns;
    EXPECT_GT(t, before) << "move " << i << ": placed before it was made";
    // One period (0.5 ms) and the wake-up; 2 ms leaves room for a loaded machine's normal
    // priority (no SCHED_FIFO without the privilege), not for a millisecond stamp's 3 ms.
    EXPECT_LT(t - before, 2'000'000) << "move " << i;
    g.takePresses(presses);
  }
  EXPECT_EQ(presses.size(), 10u);
  for (const ButtonPress& b : presses) EXPECT_EQ(b.button, SDL_CONTROLLER_BUTTON_X);
  EXPECT_GE(poller.stamps().matched(), 40);  // controller and joystick event of every move
  pump_.useJoystickStamps(nullptr);
}

TEST(JoystickStamps, AnEventIsMatchedByItsContentOlderEntriesAreDropped) {
  auto axis = [](Uint32 stamp, Sint16 v) {
    SDL_Event e{};
    e.type = SDL_CONTROLLERAXISMOTION;
    e.common.timestamp = stamp;
    e.caxis.which = 3;
    e.caxis.value = v;
    return e;
  };
  JoystickStamps s;
  s.record(axis(10, 100), 1000);
  s.record(axis(10, 200), 1100);
  s.record(axis(11, 100), 1200);
  s.record(axis(11, 100), 1300);  // the same content again: taken in order
  EXPECT_FALSE(s.take(axis(9, 100)));
  EXPECT_EQ(s.take(axis(10, 200)), 1100);  // the first entry was never drained (flushed)
  EXPECT_FALSE(s.take(axis(10, 100))) << "dropped with the match after it";
  EXPECT_EQ(s.take(axis(11, 100)), 1200);
  EXPECT_EQ(s.take(axis(11, 100)), 1300);
  EXPECT_EQ(s.size(), 0u);
  EXPECT_EQ(s.matched(), 3);
  EXPECT_EQ(s.unmatched(), 2);
  EXPECT_TRUE(JoystickStamps::isJoystickEvent(SDL_JOYBUTTONDOWN));
  EXPECT_TRUE(JoystickStamps::isJoystickEvent(SDL_CONTROLLERDEVICEREMOVED));
  EXPECT_FALSE(JoystickStamps::isJoystickEvent(SDL_MOUSEMOTION));
  EXPECT_FALSE(JoystickStamps::isJoystickEvent(SDL_FINGERDOWN));
}

TEST_F(VirtualJoystick, UnplugReportsLostReplugReportsBack) {
  GamepadInput g({});
  pump(g);
  ASSERT_EQ(g.state(), DeviceState::Connected);
  const std::string guid = g.id();
  EXPECT_FALSE(guid.empty());
  setAxis(10000);
  pump(g);
  events_.clear();
  detach();
  pump(g);
  EXPECT_EQ(g.state(), DeviceState::Lost);
  ASSERT_EQ(events_.size(), 1u);
  EXPECT_EQ(events_[0].kind, DeviceEvent::Kind::Lost);
  EXPECT_EQ(deviceEventName(events_[0].kind), "device_lost");
  // Replugged (the same model, so the same GUID) with the stick elsewhere: back, and its
  // current position is the input.
  attach();
  setAxis(-20000);
  pump(g);
  pump(g);
  EXPECT_EQ(g.state(), DeviceState::Connected);
  ASSERT_GE(events_.size(), 2u);
  EXPECT_EQ(events_[1].kind, DeviceEvent::Kind::Back);
  EXPECT_EQ(g.id(), guid);
  EXPECT_NEAR(g.value(), -20000.0 / 32768.0, 1e-12);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::ui
