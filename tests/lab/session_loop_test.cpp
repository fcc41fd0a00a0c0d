// A protocol session in the real-time loop (lab/session_loop.h) under a private Xvfb, written to a
// real SQLite database: SDL's virtual joystick plays a scripted axis sequence through a short
// protocol (the trial rows, their samples and frames are in the file); an X-server screenshot shows
// the scene where the state says; injected clicks (XTest) work the session panel (start, abort
// trial, pause, abort session); unplugging the joystick mid-trial holds the trial, logs device_lost
// in the events table, and loses no step.
//
// BALANCE_DOCS_DIR set: the screenshots of the README's walkthrough are written there
// (docs/session_*.png; scripts/docs_screenshots.sh).

#include <gtest/gtest.h>

#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "data/trial_reader.h"
#include "data/trial_store.h"
#include "lab/session_loop.h"
#include "protocols/protocol_parser.h"
#include "tests/lab/loop_fixtures.h"
#include "tests/ui/fixtures.h"

namespace balance::lab {
namespace {
namespace BALANCE_UNITY_ID {

testing::XvfbServer& xvfb() {
  // Two 1280-px windows side by side for the two-window test (console on "a second monitor").
  return testing::sharedXvfb("2560x800x24");
}

// Three 1.5 s trials of the ball on a see-saw under angle control, with short phases. The
// stick sets the see-saw's angle (gain 0.02 rad at full deflection), so the ball rolls
// slowly and stays on for the whole trial whatever the script does.
constexpr double kDuration = 1.5;  // s
constexpr double kDt = 0.001;      // s

std::string protocolText() {
  testing::SeeSawProtocol p;
  p.study = "window test";
  p.duration = "1.5";
  p.countdown = "0.5";
  p.feedback = "0.3";
  p.rest = "0.2";
  p.repetitions = 3;
  p.instructions = "Keep the ball on the see-saw.";
  p.condition = "delay 0.1 s";
  return testing::seeSawProtocol(p);
}
const std::string kProtocol = protocolText();

protocols::Protocol protocol() {
  const protocols::ProtocolLoad load = protocols::parseProtocol(kProtocol, "window-test.toml");
  if (!load.protocol) throw std::runtime_error("test protocol does not parse");
  return *load.protocol;
}

protocols::SessionInfo info() {
  protocols::SessionInfo i;
  i.subject = "S07";
  i.seed = 11;
  i.protocol_path = "window-test.toml";
  i.protocol_text = kProtocol;
  i.input_source = "joystick";
  return i;
}

using testing::blob;
using testing::Centroid;
using testing::grabWindow;
using testing::saveDocsPng;
using testing::XShot;

class SessionWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(xvfb().display().empty());
    joystick_.start();
    db_ = testing::tempPath(
        "balance_session_loop",
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".db");
  }
  void TearDown() override {
    joystick_.stop();
    for (const char* suffix : {"", "-wal", "-shm", ".lock"}) std::filesystem::remove(db_ + suffix);
  }
  void attach() { joystick_.attach(); }
  void detach() { joystick_.detach(); }
  void setAxis(Sint16 v) { joystick_.setAxis(v); }

  std::unique_ptr<SessionLoop> open(protocols::TrialSink& sink, bool unattended,
                                    std::optional<double> latency_threshold = std::nullopt,
                                    bool console_window = false) {
    SessionLoopOptions o;
    o.latency_threshold = latency_threshold;
    if (console_window) {  // side by side: the subject's window left, the console's right
      o.console_window = true;
      o.window.x = 0;
      o.window.y = 0;
      o.console_config.x = 1280;
      o.console_config.y = 0;
    }
    o.input = "joystick";
    o.window.width = 1280;  // the default size: the console's panels leave the scene free
    o.window.height = 720;
    o.auto_start = unattended;
    o.close_at_end = unattended;
    return std::make_unique<SessionLoop>(protocol(), info(), sink, protocols::SessionOptions{}, o);
  }

  // Frames until `done` (at most `limit` frames); false if it never was.
  static bool until(SessionLoop& w, const std::function<bool()>& done, int limit = 2000) {
    for (int i = 0; i < limit; ++i) {
      if (done()) return true;
      w.frame();
    }
    return done();
  }

  void click(SessionLoop& w, const char* id) {
    const auto r = w.console()->controlRect(id);
    ASSERT_TRUE(r.has_value()) << "no control " << id;
    SDL_Window* console = w.consoleWindow() ? w.consoleWindow()->handle() : w.window().handle();
    testing::clickAt(console, *r, [&] { w.frame(); });
  }

  static bool running(const SessionLoop& w) { return w.session().acceptsSteps(); }

  std::string db_;
  testing::VirtualJoystick joystick_;
};

TEST_F(SessionWindowTest, VirtualJoystickPlaysAShortSessionIntoTheDatabase) {
  const Sint16 script[] = {0, 16384, -8192, 32767, -32768, 4096};
  std::vector<double> expected_u;
  for (Sint16 v : script) expected_u.push_back(v < 0 ? v / 32768.0 : v / 32767.0);
  {
    const auto store = data::openTrialStore(db_);
    auto win = open(*store, true);
    bool shot_checked = false;
    int frames = 0;
    for (; frames < 3000; ++frames) {
      setAxis(script[(frames / 10) % 6]);
      if (!win->frame()) break;
      if (!shot_checked && running(*win) && win->session().simulation()->time() > 0.5) {
        win->frame();
        const XShot shot = grabWindow(win->window().handle());
        const auto* item = win->lastDrawList().find("ball");
        ASSERT_NE(item, nullptr);
        const auto& ball = std::get<ui::Circle>(item->geometry);
        const ui::Vec2 want = win->scene()->view().toPixel(ball.centre);
        const Centroid c = blob(shot, ui::palette::kBall);
        ASSERT_GT(c.n, 300) << "no ball on screen";
        EXPECT_NEAR(c.x, want.x, 1.5);
        EXPECT_NEAR(c.y, want.y, 1.5);
        EXPECT_GT(blob(shot, ui::palette::kBeam).n, 1500) << "no see-saw on screen";
        saveDocsPng(shot, "session_subject_console.png");
        shot_checked = true;
        if (std::getenv("BALANCE_DOCS_DIR") != nullptr) {
          // The subject's view alone (F1 hides the console).
          win->console()->setVisible(false);
          win->frame();
          win->frame();
          saveDocsPng(grabWindow(win->window().handle()), "session_subject.png");
          win->console()->setVisible(true);
        }
      }
    }
    ASSERT_TRUE(win->session().finished()) << "the session did not end in " << frames << " frames";
    EXPECT_EQ(win->session().status(), "completed");
    EXPECT_TRUE(shot_checked);
    store->flush();
  }

  data::TrialReader reader(db_);
  const auto sessions = reader.sessions();
  ASSERT_EQ(sessions.size(), 1u);
  EXPECT_EQ(sessions[0].status, "completed");
  EXPECT_EQ(sessions[0].mode, "window");
  EXPECT_EQ(sessions[0].input_source, "joystick");
  EXPECT_EQ(sessions[0].display_width, 1280);
  const auto trials = reader.trials();
  ASSERT_EQ(trials.size(), 3u);
  const std::int64_t steps = std::llround(kDuration / kDt);
  std::map<std::int64_t, std::int64_t> frames_per_trial;
  for (const auto& f : reader.frames(sessions[0].id)) {
    ASSERT_TRUE(f.trial_id.has_value()) << "a frame outside a trial";
    ++frames_per_trial[*f.trial_id];
  }
  for (const auto& t : trials) {
    EXPECT_EQ(t.outcome.value_or(""), "succeeded") << "trial " << t.index;  // survived 1.5 s
    EXPECT_NEAR(t.visual_delay, 0.1, 1e-12);
    // Every step of the trial is in the file, in order, and its input is one of the script's.
    std::int64_t n = 0;
    std::map<double, int> seen;
    reader.forEachSample(t.id, [&](const data::StoredSample& s) {
      EXPECT_EQ(s.step, n);
      ++n;
      const bool known = std::any_of(expected_u.begin(), expected_u.end(),
                                     [&](double u) { return std::abs(u - s.input) < 1e-12; });
      EXPECT_TRUE(known) << "step " << s.step << " input " << s.input;
      ++seen[s.input];
    });
    EXPECT_EQ(n, steps) << "trial " << t.index;
    EXPECT_GE(seen.size(), 3u) << "the script's axis changes did not reach trial " << t.index;
    // One frame row per frame shown while the trial ran: about 90 in 1.5 s at 60 Hz (fewer
    // when a loaded machine drops frames), none before or after the running phase.
    EXPECT_GE(frames_per_trial[t.id], 30) << "trial " << t.index;
    EXPECT_LE(frames_per_trial[t.id], 100) << "trial " << t.index;
  }
  const auto events = reader.events(sessions[0].id);
  const auto count = [&](const std::string& kind) {
    return std::count_if(events.begin(), events.end(),
                         [&](const auto& e) { return e.kind == kind; });
  };
  EXPECT_EQ(count("start"), 3);
  EXPECT_EQ(count("frame_pacing"), 1);
}

// The latency check inside a protocol session: the corner patch follows the stick's
// crossings of the threshold in the very frame that drained them (in the instructions, the
// trials and the rests alike), every flip that reached the screen is a latency_patch event,
// and the session ends with one software_latency event summarising every frame that had new
// input: the stick moves every 10th frame, so that is exactly one sample per move.
TEST_F(SessionWindowTest, LatencyCheckPatchAndTheSessionsSoftwareLatencyEstimate) {
  constexpr double kThreshold = 0.5;
  int moves = 0;
  std::size_t flips = 0;
  std::int64_t samples = 0;
  // The session ends inside a frame (its advance), before that frame is presented: the
  // summary then holds the samples of the frames before it, and that frame's flip, if any,
  // is not logged (the session is over). What the earlier frames had, exactly:
  std::int64_t samples_at_end = -1;
  std::size_t flips_at_end = 0;
  {
    const auto store = data::openTrialStore(db_);
    auto win = open(*store, true, kThreshold);
    ASSERT_NE(win->latencyCheck(), nullptr);
    Sint16 axis = 0;
    int frames = 0;
    for (; frames < 3000; ++frames) {
      if (frames % 10 == 5) {
        axis = axis == 0 ? 32767 : 0;  // u = 1 (above the threshold) or 0
        setAxis(axis);
        ++moves;
      }
      const std::int64_t samples_before = win->inputLatency().samples();
      const std::size_t flips_before = win->latencyCheck()->latenciesMs().size();
      const bool more = win->frame();
      if (win->session().finished() && samples_at_end < 0) {
        samples_at_end = samples_before;
        flips_at_end = flips_before;
      }
      if (!more) break;
      const auto* patch = win->lastDrawList().find("latency_patch");
      ASSERT_NE(patch, nullptr) << "frame " << frames;
      const ui::Color want = axis > 0 ? ui::palette::kFlashOn : ui::palette::kFlashOff;
      ASSERT_EQ(std::get<ui::Polygon>(patch->geometry).fill.r, want.r) << "frame " << frames;
    }
    ASSERT_TRUE(win->session().finished());
    flips = win->latencyCheck()->latenciesMs().size();
    samples = win->inputLatency().samples();
    for (float ms : win->inputLatency().latenciesMs()) {
      EXPECT_GE(ms, 0.0f);     // presented after the event
      EXPECT_LT(ms, 1000.0f);  // and in the frame that drained it
    }
    store->flush();
  }
  EXPECT_EQ(flips, static_cast<std::size_t>(moves));
  EXPECT_EQ(samples, moves);
  data::TrialReader reader(db_);
  const auto sessions = reader.sessions();
  ASSERT_EQ(sessions.size(), 1u);
  std::size_t patch_events = 0;
  std::vector<nlohmann::json> summaries;
  for (const auto& e : reader.events(sessions[0].id)) {
    if (e.kind == "latency_patch") ++patch_events;
    if (e.kind == "software_latency") {
      EXPECT_FALSE(e.trial_id.has_value()) << "a session event";
      summaries.push_back(nlohmann::json::parse(e.payload_json));
    }
  }
  EXPECT_EQ(patch_events, flips_at_end);
  ASSERT_EQ(summaries.size(), 1u);
  std::cout << "software_latency: " << summaries[0].dump() << '\n';  // for the closing notes
  EXPECT_EQ(summaries[0]["device"], "joystick");
  EXPECT_EQ(summaries[0]["frames_with_input"].get<std::int64_t>(), samples_at_end);
  EXPECT_GT(summaries[0]["p50_ms"].get<double>(), 0.0);
  EXPECT_LE(summaries[0]["p50_ms"].get<double>(), summaries[0]["max_ms"].get<double>());
  EXPECT_EQ(summaries[0]["latency_check"]["threshold"], kThreshold);
}

// The console in a window of its own (the experimenter's monitor): the subject's window
// shows the scene and nothing of the console, the console's window has the controls, and
// clicks there work the session.
TEST_F(SessionWindowTest, TheConsoleInItsOwnWindowLeavesTheSubjectsViewAlone) {
  const auto store = data::openTrialStore(db_);
  auto win = open(*store, false, std::nullopt, true);
  ASSERT_NE(win->consoleWindow(), nullptr);
  EXPECT_NE(SDL_GetWindowID(win->consoleWindow()->handle()),
            SDL_GetWindowID(win->window().handle()));
  for (int i = 0; i < 5; ++i) win->frame();
  ASSERT_EQ(win->session().phase(), protocols::SessionPhase::Instructions);
  const auto start = win->console()->controlRect("start");
  ASSERT_TRUE(start.has_value());
  const XShot subject = grabWindow(win->window().handle());
  const XShot console = grabWindow(win->consoleWindow()->handle());
  const int bx = static_cast<int>(start->cx()), by = static_cast<int>(start->cy());
  // Where the console's Start button is in its window, the subject's window is background
  // (the instructions are centred, lower down).
  const std::uint32_t bg = (std::uint32_t(ui::palette::kBackground.r * 255 + 0.5f) << 16) |
                           (std::uint32_t(ui::palette::kBackground.g * 255 + 0.5f) << 8) |
                           std::uint32_t(ui::palette::kBackground.b * 255 + 0.5f);
  EXPECT_EQ(subject.at(bx, by) & 0xFFFFFFu, bg);
  EXPECT_NE(console.at(bx, by) & 0xFFFFFFu, bg);
  EXPECT_LT(blob(subject, ui::palette::kBackground, 2).n, subject.w * subject.h);  // the text
  saveDocsPng(console, "session_console_window.png");
  click(*win, "start");  // "Continue", in the console's window
  ASSERT_EQ(win->session().phase(), protocols::SessionPhase::Trial);
  click(*win, "start");  // the trial
  ASSERT_TRUE(
      until(*win, [&] { return running(*win) && win->session().simulation()->time() > 0.3; }));
  win->frame();
  const XShot shot = grabWindow(win->window().handle());
  const auto* item = win->lastDrawList().find("ball");
  ASSERT_NE(item, nullptr);
  const ui::Vec2 want = win->scene()->view().toPixel(std::get<ui::Circle>(item->geometry).centre);
  const Centroid c = blob(shot, ui::palette::kBall);
  ASSERT_GT(c.n, 300) << "no ball in the subject's window";
  EXPECT_NEAR(c.x, want.x, 1.5);
  EXPECT_NEAR(c.y, want.y, 1.5);
  saveDocsPng(shot, "session_subject_window.png");
  click(*win, "abort_session");
  EXPECT_TRUE(win->session().finished());
}

TEST_F(SessionWindowTest, InjectedClicksStartAbortPauseAndEndTheSession) {
  std::int64_t aborted_trial_index = 0;
  {
    const auto store = data::openTrialStore(db_);
    auto win = open(*store, false);
    // Instructions wait for the experimenter.
    for (int i = 0; i < 5; ++i) win->frame();
    ASSERT_EQ(win->session().phase(), protocols::SessionPhase::Instructions);
    EXPECT_NE(win->message().find("Keep the ball"), std::string::npos);
    saveDocsPng(grabWindow(win->window().handle()), "session_instructions.png");
    click(*win, "start");  // "Continue"
    ASSERT_EQ(win->session().phase(), protocols::SessionPhase::Trial);
    EXPECT_EQ(win->session().trial()->phase(), protocols::TrialPhase::Ready);
    EXPECT_EQ(win->message(), "trial 1 of 3\nget ready");
    // A note typed into the console's field (XTest keys) and logged with its button.
    click(*win, "note_field");
    testing::fakeType("subject sneezed");
    for (int i = 0; i < 3; ++i) win->frame();
    click(*win, "log_note");
    click(*win, "start");  // the trial
    ASSERT_TRUE(until(*win, [&] { return win->countdown() == "1" || running(*win); }));
    if (!running(*win)) saveDocsPng(grabWindow(win->window().handle()), "session_countdown.png");
    ASSERT_TRUE(until(*win, [&] { return running(*win); }));
    click(*win, "abort_trial");
    ASSERT_FALSE(running(*win));
    ASSERT_EQ(win->session().results().size(), 1u);
    EXPECT_EQ(win->session().results()[0].outcome, "aborted");
    aborted_trial_index = win->session().results()[0].index;
    // Pause: no further trial once this one's feedback and rest are over.
    click(*win, "pause");
    EXPECT_TRUE(win->session().pausePending() ||
                win->session().phase() == protocols::SessionPhase::Paused);
    ASSERT_TRUE(
        until(*win, [&] { return win->session().phase() == protocols::SessionPhase::Paused; }));
    for (int i = 0; i < 30; ++i) win->frame();
    EXPECT_EQ(win->session().phase(), protocols::SessionPhase::Paused);
    click(*win, "abort_session");
    EXPECT_TRUE(win->session().finished());
    EXPECT_EQ(win->session().status(), "aborted");
    store->flush();
  }
  data::TrialReader reader(db_);
  const auto sessions = reader.sessions();
  ASSERT_EQ(sessions.size(), 1u);
  EXPECT_EQ(sessions[0].status, "aborted");
  const auto trials = reader.trials();
  ASSERT_GE(trials.size(), 1u);
  EXPECT_EQ(trials[0].index, aborted_trial_index);
  EXPECT_EQ(trials[0].outcome.value_or(""), "aborted");
  const auto events = reader.events(sessions[0].id);
  const auto has = [&](const std::string& kind, const std::string& payload_part = "") {
    return std::any_of(events.begin(), events.end(), [&](const auto& e) {
      return e.kind == kind && e.payload_json.find(payload_part) != std::string::npos;
    });
  };
  EXPECT_TRUE(has("note", "subject sneezed"));
  EXPECT_TRUE(has("abort"));
  EXPECT_TRUE(has("pause"));
  EXPECT_TRUE(has("session_abort"));
}

TEST_F(SessionWindowTest, WithoutTheConsoleSpaceIsTheStartButton) {
  const auto store = data::openTrialStore(db_);
  auto win = open(*store, false);
  int wx = 0, wy = 0;
  SDL_GetWindowPosition(win->window().handle(), &wx, &wy);
  testing::fakeMotion(wx + 640, wy + 360);  // X's focus follows the pointer
  for (int i = 0; i < 3; ++i) win->frame();
  // With the console shown, Space does nothing (the experimenter may be typing a note).
  testing::fakeType(" ");
  for (int i = 0; i < 3; ++i) win->frame();
  ASSERT_EQ(win->session().phase(), protocols::SessionPhase::Instructions);
  win->console()->setVisible(false);
  testing::fakeType(" ");
  for (int i = 0; i < 3; ++i) win->frame();
  ASSERT_EQ(win->session().phase(), protocols::SessionPhase::Trial);
  EXPECT_EQ(win->session().trial()->phase(), protocols::TrialPhase::Ready);
  testing::fakeType(" ");
  for (int i = 0; i < 3; ++i) win->frame();
  EXPECT_NE(win->session().trial()->phase(), protocols::TrialPhase::Ready);
}

TEST_F(SessionWindowTest, UnpluggingMidTrialHoldsItLogsDeviceLostAndLosesNothing) {
  std::int64_t frozen = 0;
  {
    const auto store = data::openTrialStore(db_);
    auto win = open(*store, true);
    setAxis(8000);
    ASSERT_TRUE(
        until(*win, [&] { return running(*win) && win->session().simulation()->time() > 0.4; }));
    detach();
    win->frame();
    win->frame();
    ASSERT_TRUE(win->held());
    frozen = win->session().simulation()->stepIndex();
    for (int i = 0; i < 20; ++i) win->frame();
    EXPECT_EQ(win->session().simulation()->stepIndex(), frozen) << "physics ran without a device";
    EXPECT_TRUE(win->session().acceptsSteps()) << "the trial ended instead of waiting";
    EXPECT_EQ(win->message(), "paused: the controller was disconnected");
    saveDocsPng(grabWindow(win->window().handle()), "session_device_lost.png");
    // Resume is refused while the device is away.
    win->start();
    EXPECT_TRUE(win->held());
    attach();
    setAxis(-6000);
    ASSERT_TRUE(until(
        *win, [&] { return win->deviceBack(); }, 20));
    for (int i = 0; i < 5; ++i) win->frame();
    EXPECT_EQ(win->session().simulation()->stepIndex(), frozen) << "resumed without Resume";
    click(*win, "start");  // "Resume"
    EXPECT_FALSE(win->held());
    ASSERT_TRUE(until(*win, [&] { return win->session().finished(); }));
    EXPECT_EQ(win->session().status(), "completed");
    store->flush();
  }
  data::TrialReader reader(db_);
  const auto sessions = reader.sessions();
  ASSERT_EQ(sessions.size(), 1u);
  const auto trials = reader.trials();
  ASSERT_EQ(trials.size(), 3u);
  const auto events = reader.events(sessions[0].id);
  const auto lost = std::find_if(events.begin(), events.end(),
                                 [](const auto& e) { return e.kind == "device_lost"; });
  ASSERT_NE(lost, events.end()) << "no device_lost event in the database";
  ASSERT_TRUE(lost->trial_id.has_value());
  EXPECT_EQ(*lost->trial_id, trials[0].id);
  EXPECT_NEAR(lost->t, frozen * kDt, 1e-9);  // at the sim time the trial stopped
  for (const char* kind : {"device_back", "device_resume"}) {
    EXPECT_TRUE(std::any_of(events.begin(), events.end(), [&](const auto& e) {
      return e.kind == kind;
    })) << kind;
  }
  // Nothing lost: the interrupted trial has every step, before and after the hold, in order,
  // and ran to its end; the input after the hold is the replugged stick's.
  std::int64_t n = 0;
  double last_u = 0;
  reader.forEachSample(trials[0].id, [&](const data::StoredSample& s) {
    EXPECT_EQ(s.step, n);
    ++n;
    last_u = s.input;
  });
  EXPECT_EQ(n, std::llround(kDuration / kDt));
  EXPECT_NEAR(last_u, -6000.0 / 32768.0, 1e-12);
  EXPECT_EQ(trials[0].outcome.value_or(""), "succeeded");
}

// The stick on a cart in the window with no visual delay (stick-critical-delay.toml's
// staircase starts there): every frame's lead (frame start to presentation) is longer than
// the delay, so the state it wants is in the future and the simulation shows its newest. The
// following camera (issue 19) must aim at the state shown: asked at the frame's presentation
// time instead, it threw "display time ... is after the history" on the first such frame.
TEST_F(SessionWindowTest, TheStickWithoutVisualDelayRunsItsSessionInTheWindow) {
  const std::string text = R"(
[study]
name = "stick window test"
version = "1"
[defaults]
plant = "stick-cart"
actuation = "force"
params = { l = 1.0 }
duration = 2.0
countdown = 0.3
feedback = 0.2
rest = 0.2
initial = { phi = 0.02 }
success.mode = "survive"
[defaults.model]
gains = { P = 1.5, D = 0.22 }
reaction_delay = 0.06
[[blocks]]
name = "no delay"
repetitions = 2
[[blocks.conditions]]
visual_delay = 0.0
)";
  const protocols::ProtocolLoad load = protocols::parseProtocol(text, "stick-window.toml");
  ASSERT_TRUE(load.protocol) << "the test's protocol does not parse";
  protocols::SessionInfo i = info();
  i.protocol_text = text;
  i.input_source = "model";
  SessionLoopOptions o = testing::unattendedLoop("model", 1280, 720);
  o.console = true;
  const auto store = data::openTrialStore(db_);
  SessionLoop win(*load.protocol, i, *store, protocols::SessionOptions{}, o);
  int frames = 0;
  while (frames < 3000 && win.frame()) ++frames;
  ASSERT_TRUE(win.session().finished()) << "the session did not end in " << frames << " frames";
  EXPECT_EQ(win.session().status(), "completed");
  const auto& shortfalls = win.delayShortfallsMs();
  ASSERT_FALSE(shortfalls.empty());
  EXPECT_GT(*std::max_element(shortfalls.begin(), shortfalls.end()), 0.0f)
      << "no frame wanted a state from the future: the case this test is about did not occur";
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::lab
