// The windowed application under a private Xvfb: a screenshot taken from the X server shows
// the scene where the state says; injected mouse clicks (XTest, through the X server, SDL
// and ImGui) work the console's controls; SDL's virtual joystick drives the trial with the
// latest-event rule; unplugging it mid-trial pauses the trial and logs device_lost, nothing
// lost; the latency-check patch flashes and its software latency is measured.

#include <gtest/gtest.h>

#include <SDL.h>

#include <algorithm>
#include <cmath>

#include "app/realtime/clock.h"
#include "app/window_app.h"
#include "protocols/memory_sink.h"
#include "tests/ui/keep_gl_loaded.h"
#include "tests/ui/x11_screen.h"
#include "tests/ui/xvfb_server.h"
#include "ui/color.h"

namespace balance::app {
namespace {

testing::XvfbServer& xvfb() {
  static testing::XvfbServer server;
  testing::keepGlLibrariesLoaded();
  return server;
}

WindowAppOptions ballBeam(const std::string& input) {
  WindowAppOptions o;
  o.trial.plant = sim::PlantKind::BallBeam;
  o.trial.actuation = sim::Actuation::Effort;
  o.trial.visual_delay = 0.05;
  o.trial.duration = 600;
  o.trial.initial = {{"x", 0.1}};
  if (input == "model") {
    // Paper 000 model 1.4.2 with the README's gains at tau = 0.08 s.
    o.trial.reaction_delay = 0.08;
    o.trial.gains = {{"Px", -12.1845}, {"Dx", -3.86346}, {"Ppsi", 16.3059}, {"Dpsi", 4.41983}};
  } else {
    // A device drives the see-saw's angle: the ball rolls but the beam follows the stick.
    o.trial.actuation = sim::Actuation::Position;
    o.trial.mapping.gain = 0.02;  // rad at full deflection: the ball stays on for seconds
    o.trial.model_subject = false;
  }
  o.input = input;
  o.window.width = 960;
  o.window.height = 540;
  return o;
}

using testing::XShot;

XShot grab(SDL_Window* win) {
  int x = 0, y = 0, w = 0, h = 0;
  SDL_GetWindowPosition(win, &x, &y);
  SDL_GetWindowSize(win, &w, &h);
  return testing::grabScreen(x, y, w, h);
}

struct Centroid {
  double x = 0, y = 0;
  int n = 0;
};

Centroid blob(const XShot& s, const ui::Color& c, int tol = 30) {
  const int r = int(c.r * 255 + 0.5), g = int(c.g * 255 + 0.5), b = int(c.b * 255 + 0.5);
  Centroid out;
  for (int y = 0; y < s.h; ++y) {
    for (int x = 0; x < s.w; ++x) {
      const std::uint32_t p = s.at(x, y);
      if (std::abs(int(p >> 16) - r) <= tol && std::abs(int((p >> 8) & 255) - g) <= tol &&
          std::abs(int(p & 255) - b) <= tol) {
        out.x += x + 0.5;
        out.y += y + 0.5;
        ++out.n;
      }
    }
  }
  if (out.n > 0) {
    out.x /= out.n;
    out.y /= out.n;
  }
  return out;
}

void click(SDL_Window* win, WindowApp& app, const ui::ControlRect& r) {
  int wx = 0, wy = 0;
  SDL_GetWindowPosition(win, &wx, &wy);
  testing::fakeMotion(wx + static_cast<int>(r.cx()), wy + static_cast<int>(r.cy()));
  for (int i = 0; i < 3; ++i) app.frame();
  testing::fakeButton(true);
  for (int i = 0; i < 3; ++i) app.frame();
  testing::fakeButton(false);
  for (int i = 0; i < 3; ++i) app.frame();
}

class WindowAppTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_FALSE(xvfb().display().empty()); }
};

TEST_F(WindowAppTest, XServerScreenshotShowsTheSceneWhereTheStateSays) {
  WindowApp app(ballBeam("model"));
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(app.frame());
  const XShot shot = grab(app.window().handle());
  const auto& ball = std::get<ui::Circle>(app.lastDrawList().find("ball")->geometry);
  const ui::Vec2 want = app.scene().view().toPixel(ball.centre);
  const Centroid c = blob(shot, ui::palette::kBall);
  ASSERT_GT(c.n, 500) << "no ball on screen";
  EXPECT_NEAR(c.x, want.x, 1.0);
  EXPECT_NEAR(c.y, want.y, 1.0);
  EXPECT_GT(blob(shot, ui::palette::kBeam).n, 2000) << "no see-saw on screen";
  // The trial runs in real time: 30 frames at 60 Hz are about half a second of sim time.
  EXPECT_GT(app.simulation().time(), 0.3);
  EXPECT_EQ(app.simulation().failure(), nullptr);
}

TEST_F(WindowAppTest, InjectedClicksPauseAndResumeTheTrial) {
  WindowApp app(ballBeam("model"));
  for (int i = 0; i < 5; ++i) app.frame();
  const auto pause = app.console()->controlRect("pause");
  ASSERT_TRUE(pause.has_value());
  click(app.window().handle(), app, *pause);
  ASSERT_TRUE(app.paused()) << "the Pause button did not respond to the click";
  const std::int64_t frozen = app.simulation().stepIndex();
  for (int i = 0; i < 10; ++i) app.frame();
  EXPECT_EQ(app.simulation().stepIndex(), frozen);
  const auto resume = app.console()->controlRect("resume");
  ASSERT_TRUE(resume.has_value());
  click(app.window().handle(), app, *resume);
  EXPECT_FALSE(app.paused());
  for (int i = 0; i < 5; ++i) app.frame();
  EXPECT_GT(app.simulation().stepIndex(), frozen);
}

class VirtualJoystickWindow : public WindowAppTest {
 protected:
  void SetUp() override {
    WindowAppTest::SetUp();
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    ASSERT_EQ(SDL_InitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER), 0);
    attach();
  }
  void TearDown() override {
    if (joy_ != nullptr) detach();
    SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER);
  }
  void attach() {
    index_ = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, 6, 15, 1);
    ASSERT_GE(index_, 0) << SDL_GetError();
    joy_ = SDL_JoystickOpen(index_);
    ASSERT_NE(joy_, nullptr);
  }
  void detach() {
    SDL_JoystickClose(joy_);
    joy_ = nullptr;
    SDL_JoystickDetachVirtual(index_);
  }
  // Moves the stick; returns the steady time just before (the event cannot be earlier).
  std::int64_t setAxis(Sint16 v) {
    const std::int64_t t = steadyNowNs();
    SDL_JoystickSetVirtualAxis(joy_, 0, v);
    return t;
  }
  SDL_Joystick* joy_ = nullptr;
  int index_ = -1;
};

TEST_F(VirtualJoystickWindow, ScriptedAxisDrivesTheTrialWithTheLatestEventRule) {
  protocols::MemorySink sink;
  WindowAppOptions o = ballBeam("joystick");
  o.sink = &sink;
  WindowApp app(o);
  const Sint16 script[] = {0, 16384, -8192, 32767, 0};
  std::vector<std::int64_t> moved_at;
  std::vector<FrameReport> reports;
  int frames = 0;
  for (Sint16 v : script) {
    moved_at.push_back(setAxis(v));
    for (int i = 0; i < 12; ++i, ++frames) {
      ASSERT_TRUE(app.frame());
      reports.push_back(app.lastFrame());
    }
  }
  ASSERT_EQ(sink.trials.size(), 1u);
  ASSERT_EQ(app.simulation().failure(), nullptr) << "the ball fell: the script is too strong";
  const auto& samples = sink.trials[0].samples;
  // Every physics step was logged, in order.
  ASSERT_EQ(static_cast<std::int64_t>(samples.size()), app.simulation().stepIndex());
  for (std::size_t k = 0; k < samples.size(); ++k) ASSERT_EQ(samples[k].step, std::int64_t(k));
  // (A loaded machine may stall the loop into re-syncs; wallTimeOfStep accounts for them.)
  // The input of each step is the script's value in force at that step's start: a change
  // shows only at steps starting at or after the stick moved (causal) and within two frames
  // plus the 1 ms stamp resolution.
  std::size_t seg = 0;
  const double period_ns = app.framePeriodS() * 1e9;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    if (samples[k].input == samples[k - 1].input) continue;
    while (seg + 1 < moved_at.size() &&
           std::abs(samples[k].input -
                    std::min(1.0, script[seg + 1] / (script[seg + 1] < 0 ? 32768.0 : 32767.0))) >
               1e-12) {
      ++seg;
    }
    ++seg;
    ASSERT_LT(seg, moved_at.size()) << "unexpected input " << samples[k].input << " at step " << k;
    const std::int64_t step_wall = app.scheduler().wallTimeOfStep(static_cast<std::int64_t>(k));
    EXPECT_GE(step_wall, moved_at[seg]) << "step " << k << " used an input before it happened";
    EXPECT_LE(step_wall - moved_at[seg], 2 * period_ns + 2e6) << "step " << k;
  }
  // Frames: one record per frame presented, each showing exactly the state tau_v before
  // its predicted presentation (unless that state is not computed yet).
  const auto& f = sink.trials[0].frames;
  ASSERT_EQ(static_cast<int>(f.size()), frames);
  ASSERT_EQ(reports.size(), f.size());
  std::vector<double> err;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(f[i].present_s, f[i - 1].present_s);
    }
    EXPECT_DOUBLE_EQ(f[i].sim_time_shown, reports[i].shown_state_t);
    if (reports[i].shown_state_t == reports[i].wanted_state_t) {
      EXPECT_NEAR(reports[i].shown_state_t, reports[i].predicted_present_t - 0.05, 1e-9) << i;
    }
    err.push_back(std::abs(f[i].present_s - reports[i].predicted_present_s));
  }
  // How good the present-time prediction was (machine-dependent: reported, not asserted).
  std::sort(err.begin(), err.end());
  std::printf("present time vs its prediction: median %.2f ms, max %.2f ms\n",
              1e3 * err[err.size() / 2], 1e3 * err.back());
}

TEST_F(VirtualJoystickWindow, UnpluggingPausesTheTrialLogsItAndLosesNothing) {
  protocols::MemorySink sink;
  WindowAppOptions o = ballBeam("joystick");
  o.sink = &sink;
  WindowApp app(o);
  setAxis(12000);
  for (int i = 0; i < 10; ++i) app.frame();
  ASSERT_FALSE(app.paused());
  detach();
  app.frame();
  app.frame();
  EXPECT_TRUE(app.paused());
  EXPECT_EQ(app.status(), "paused: device lost");
  const std::int64_t frozen = app.simulation().stepIndex();
  for (int i = 0; i < 10; ++i) app.frame();
  EXPECT_EQ(app.simulation().stepIndex(), frozen);
  const auto& events = sink.trials.at(0).events;
  const auto lost = std::find_if(events.begin(), events.end(),
                                 [](const auto& e) { return e.kind == "device_lost"; });
  ASSERT_NE(lost, events.end());
  EXPECT_NEAR(lost->t, app.simulation().time(), 1e-9);  // logged at the sim time it stopped
  EXPECT_EQ(static_cast<std::int64_t>(sink.trials[0].samples.size()), frozen);
  // Resume is refused while the device is away; after it returns, resuming works.
  app.resume();
  EXPECT_TRUE(app.paused());
  attach();
  setAxis(-5000);
  app.frame();
  app.frame();
  EXPECT_NE(std::find_if(events.begin(), events.end(),
                         [](const auto& e) { return e.kind == "device_back"; }),
            events.end());
  EXPECT_EQ(app.status(), "device back: press Resume");
  app.resume();
  for (int i = 0; i < 10; ++i) app.frame();
  EXPECT_GT(app.simulation().stepIndex(), frozen);
  EXPECT_EQ(static_cast<std::int64_t>(sink.trials[0].samples.size()), app.simulation().stepIndex());
  EXPECT_NEAR(sink.trials[0].samples.back().input, -5000.0 / 32768.0, 1e-12);
}

TEST_F(VirtualJoystickWindow, LatencyPatchFlashesAndItsSoftwareLatencyIsMeasured) {
  WindowAppOptions o = ballBeam("joystick");
  o.latency_threshold = 0.5;
  o.console = false;
  WindowApp app(o);
  for (int i = 0; i < 5; ++i) app.frame();
  const auto patch = [&] {
    const XShot s = grab(app.window().handle());
    return s.at(10, s.h - 10);
  };
  EXPECT_EQ(patch(), 0x000000u);
  setAxis(32767);
  app.frame();
  app.frame();
  EXPECT_EQ(patch(), 0xFFFFFFu);
  setAxis(0);
  app.frame();
  app.frame();
  EXPECT_EQ(patch(), 0x000000u);
  const auto& lat = app.latencyCheck()->latenciesMs();
  ASSERT_EQ(lat.size(), 2u);
  for (float ms : lat) {
    EXPECT_GT(ms, 0.0f);
    EXPECT_LT(ms, 3 * 1e3 * app.framePeriodS());  // within the frame it arrived in, or the next
  }
  std::printf("software latency (event -> present): %.2f ms, %.2f ms\n", lat[0], lat[1]);
}

}  // namespace
}  // namespace balance::app
