// `balancelab window`'s trial under a private Xvfb: the one-condition protocol of its options
// (lab/one_trial_protocol.h) in the one real-time loop, with the one-trial console. A
// screenshot taken from the X server shows the scene where the state says; injected mouse
// clicks (XTest, through the X server, SDL and ImGui) work the console's controls; SDL's
// virtual joystick drives the trial with the latest-event rule; unplugging it mid-trial holds
// the trial and logs device_lost, nothing lost; the latency-check patch flashes and its
// software latency is measured; the trial ends as the protocol's criteria say.

#include <gtest/gtest.h>

#include <SDL.h>

#include <algorithm>
#include <cmath>

#include "lab/one_trial_protocol.h"
#include "lab/realtime/clock.h"
#include "lab/session_loop.h"
#include "protocols/headless_runner.h"
#include "protocols/memory_sink.h"
#include "tests/ui/window_fixtures.h"

namespace balance::lab {
namespace {
namespace BALANCE_UNITY_ID {

testing::XvfbServer& xvfb() {
  return testing::sharedXvfb();
}

// What `balancelab window` runs: its options' trial, as a one-condition protocol.
struct WindowTrial {
  sim::TrialConfig trial;
  SessionLoopOptions loop;
  std::optional<ui::TargetZone> target;
};

WindowTrial ballBeam(const std::string& input) {
  WindowTrial o;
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
  o.loop.input = input;
  o.loop.window.width = 960;
  o.loop.window.height = 540;
  o.loop.one_trial_console = true;  // as cmd_window.cpp
  o.loop.auto_start = true;
  return o;
}

// The loop as `balancelab window` opens it (app/cmd_window.cpp), into `sink`.
class WindowApp {
 public:
  WindowApp(const WindowTrial& o, protocols::TrialSink* sink = nullptr)
      : loop_(oneTrialProtocol(o.trial, "balancelab window"), info(o), sink ? *sink : discard_,
              protocols::SessionOptions{}, o.loop) {}
  static protocols::SessionInfo info(const WindowTrial& o) {
    protocols::SessionInfo i;
    i.subject = "-";
    i.seed = o.trial.seed;
    i.input_source = o.loop.input;
    return i;
  }
  bool frame() { return loop_.frame(); }
  SessionLoop& loop() { return loop_; }
  const sim::Simulation& simulation() const { return *loop_.session().simulation(); }
  bool paused() const { return loop_.held(); }
  std::string status() { return loop_.consoleModel().trial.status; }
  void resume() { loop_.start(); }

 private:
  DiscardSink discard_;
  SessionLoop loop_;
};

using testing::blob;
using testing::Centroid;
using testing::grabWindow;
using testing::XShot;

void click(SDL_Window* win, WindowApp& app, const ui::ControlRect& r) {
  testing::clickAt(win, r, [&] { app.frame(); });
}

class WindowAppTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_FALSE(xvfb().display().empty()); }
};

TEST_F(WindowAppTest, XServerScreenshotShowsTheSceneWhereTheStateSays) {
  WindowApp app(ballBeam("model"));
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(app.frame());
  const XShot shot = grabWindow(app.loop().window().handle());
  const auto& ball = std::get<ui::Circle>(app.loop().lastDrawList().find("ball")->geometry);
  const ui::Vec2 want = app.loop().scene()->view().toPixel(ball.centre);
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
  const auto pause = app.loop().console()->controlRect("pause");
  ASSERT_TRUE(pause.has_value());
  click(app.loop().window().handle(), app, *pause);
  ASSERT_TRUE(app.paused()) << "the Pause button did not respond to the click";
  const std::int64_t frozen = app.simulation().stepIndex();
  for (int i = 0; i < 10; ++i) app.frame();
  EXPECT_EQ(app.simulation().stepIndex(), frozen);
  const auto resume = app.loop().console()->controlRect("resume");
  ASSERT_TRUE(resume.has_value());
  click(app.loop().window().handle(), app, *resume);
  EXPECT_FALSE(app.paused());
  for (int i = 0; i < 5; ++i) app.frame();
  EXPECT_GT(app.simulation().stepIndex(), frozen);
}

// The trial ends by the protocol's trial criteria, the same code as a headless session: the
// model subject (deterministic: no noise) plays the same steps in the window as headless, so
// the outcome, its reason, the step it ended at and the samples logged are the headless
// run's, to the step. Strong gains survive the trial's 1 s (survive criterion: `succeeded`
// at its duration); no gains let the ball roll off (`fell` at the step it left the beam).
TEST_F(WindowAppTest, TheTrialEndsAsTheProtocolsCriteriaSayExactlyAsHeadless) {
  for (const bool stable : {true, false}) {
    WindowTrial o = ballBeam("model");
    o.trial.duration = stable ? 1.0 : 30.0;
    if (!stable) o.trial.gains = {{"Px", 0}, {"Dx", 0}, {"Ppsi", 0}, {"Dpsi", 0}};
    o.loop.console = false;
    const protocols::Protocol protocol = oneTrialProtocol(o.trial, "balancelab window");

    protocols::MemorySink headless_sink;
    protocols::SessionOptions so;
    so.model_subject = true;
    protocols::Session headless(protocol, WindowApp::info(o), headless_sink, so);
    protocols::runHeadless(headless, {});
    ASSERT_EQ(headless.results().size(), 1u);
    const protocols::TrialSummary& want = headless.results()[0];
    EXPECT_EQ(want.outcome, stable ? "succeeded" : "fell");

    protocols::MemorySink sink;
    WindowApp app(o, &sink);
    for (int i = 0; i < 3000 && !app.loop().session().finished(); ++i) app.frame();
    ASSERT_TRUE(app.loop().session().finished()) << "the trial did not end";
    EXPECT_EQ(app.loop().session().status(), "completed");
    ASSERT_EQ(app.loop().session().results().size(), 1u);
    const protocols::TrialSummary& got = app.loop().session().results()[0];
    EXPECT_EQ(got.outcome, want.outcome);
    EXPECT_EQ(got.reason, want.reason);
    EXPECT_EQ(got.survival_s, want.survival_s);
    ASSERT_EQ(sink.trials.size(), 1u);
    ASSERT_EQ(sink.trials[0].samples.size(), headless_sink.trials.at(0).samples.size());
    EXPECT_EQ(sink.trials[0].samples.back().state, headless_sink.trials[0].samples.back().state);
    EXPECT_EQ(sink.trials[0].result.outcome, want.outcome);
    // The one-trial console says how it ended; the subject read the end of the session.
    EXPECT_EQ(app.status(), want.outcome + (want.reason.empty() ? "" : ": " + want.reason));
    EXPECT_EQ(app.loop().message(), "the session is complete: thank you");
  }
}

class VirtualJoystickWindow : public WindowAppTest {
 protected:
  void SetUp() override {
    WindowAppTest::SetUp();
    joystick_.start();
  }
  void TearDown() override { joystick_.stop(); }
  void attach() { joystick_.attach(); }
  void detach() { joystick_.detach(); }
  // Moves the stick; returns the steady time just before (the event cannot be earlier).
  std::int64_t setAxis(Sint16 v) {
    const std::int64_t t = steadyNowNs();
    joystick_.setAxis(v);
    return t;
  }
  testing::VirtualJoystick joystick_;
};

TEST_F(VirtualJoystickWindow, ScriptedAxisDrivesTheTrialWithTheLatestEventRule) {
  protocols::MemorySink sink;
  WindowApp app(ballBeam("joystick"), &sink);
  const Sint16 script[] = {0, 16384, -8192, 32767, 0};
  std::vector<std::int64_t> moved_at;
  std::vector<FrameReport> reports;
  int frames = 0;
  for (Sint16 v : script) {
    moved_at.push_back(setAxis(v));
    for (int i = 0; i < 12; ++i, ++frames) {
      ASSERT_TRUE(app.frame());
      reports.push_back(app.loop().lastFrame());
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
  const double period_ns = app.loop().framePeriodS() * 1e9;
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
    const std::int64_t step_wall =
        app.loop().scheduler().wallTimeOfStep(static_cast<std::int64_t>(k));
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
  WindowApp app(ballBeam("joystick"), &sink);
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
  WindowTrial o = ballBeam("joystick");
  o.loop.latency_threshold = 0.5;
  o.loop.console = false;
  WindowApp app(o);
  for (int i = 0; i < 5; ++i) app.frame();
  const auto patch = [&] {
    const XShot s = grabWindow(app.loop().window().handle());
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
  const auto& lat = app.loop().latencyCheck()->latenciesMs();
  ASSERT_EQ(lat.size(), 2u);
  for (float ms : lat) {
    EXPECT_GT(ms, 0.0f);
    EXPECT_LT(ms,
              3 * 1e3 * app.loop().framePeriodS());  // within the frame it arrived in, or the next
  }
  std::printf("software latency (event -> present): %.2f ms, %.2f ms\n", lat[0], lat[1]);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::lab
