#pragma once
// A protocol session in the window (balancelab run PROTOCOL --window): the same
// protocols::Session the headless runner drives, here driven frame by frame from the wall
// clock, with the subject's device, the subject view (scene, countdown, short messages) and
// the experimenter console (session panel, device, frame timing, live plots).
//
// Time. The session owns no clock: each frame passes it session time, the wall time since the
// session began minus the time it was held for a lost device. While a trial runs, the physics
// follows the wall clock through a StepScheduler started at the running phase's session
// time, so the session's deadlines, the trial's sim time and the frames all agree.
//
// One frame (frame()):
//   1. drain SDL events into the device's input timeline (console events to ImGui);
//   2. device lost: hold the session (clock stopped, physics paused, `device_lost` logged);
//      back: `device_back` logged, the console offers Resume (logged `device_resume`);
//   3. session.advance(now); run the physics steps now due with the input of the latest
//      event not later than each step's start (or the script's u, or the model subject);
//   4. draw the state at (predicted present time - visual delay) with the overlay (countdown,
//      "trial 4 of 20", "rest", instructions), then the console;
//   5. present, log the frame (TrialSink::frame) while the trial runs, pace without vsync.
//
// Latency. With a device, every frame that drained new input adds a sample of the software
// latency (app/realtime/input_latency.h); the session's distribution is logged as one
// `software_latency` event just before the session ends (whatever ends it), so each
// windowed session in the database carries the estimate of the setup it ran on.
//
// Device events go to the same sink as the session's, with the session's time convention:
// the trial's sim time while a trial is recorded, session time between trials.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/realtime/frame_pacer.h"
#include "app/realtime/frame_stats.h"
#include "app/realtime/input_latency.h"
#include "app/realtime/step_scheduler.h"
#include "protocols/protocol.h"
#include "protocols/script_input.h"
#include "protocols/session.h"
#include "ui/console.h"
#include "ui/follow_camera.h"
#include "ui/gl/gl_renderer.h"
#include "ui/input/event_pump.h"
#include "ui/input/gamepad_input.h"
#include "ui/input/mouse_input.h"
#include "ui/latency_check.h"
#include "ui/panels/live_series.h"
#include "ui/scene.h"
#include "ui/sdl_window.h"

namespace balance::app {

struct SessionWindowOptions {
  // Who plays: model | script | joystick | mouse | mouse-relative | keyboard.
  std::string input = "joystick";
  const protocols::InputScript* script = nullptr;  // for input == "script"
  ui::GamepadConfig gamepad;
  ui::MouseConfig mouse;
  ui::WindowConfig window;
  bool console = true;
  // The console in a window of its own (a second monitor: console_config.display), not over
  // the subject's scene. Its window never waits for vsync: the subject's window paces.
  bool console_window = false;
  ui::WindowConfig console_config;
  double pacing_hz = 0;  // 0: the display's refresh rate, else 60 Hz
  // Instructions and trials start without the experimenter's Start, and frame() returns
  // false once the session has ended (demos, tests). Otherwise the experimenter starts each
  // block's instructions and each trial, and closes the window at the end.
  bool unattended = false;
  // Latency-check mode (ui/latency_check.h): the corner patch flips when the device's input
  // crosses this threshold; every flip is logged (`latency_patch`). Needs a device input.
  std::optional<double> latency_threshold;
};

class SessionWindow {
 public:
  // Opens the window, fills the display fields of `info`, makes the session and begins it.
  // Throws std::runtime_error (no display, no GL 3.3), protocols::SessionError.
  SessionWindow(const protocols::Protocol& protocol, protocols::SessionInfo info,
                protocols::TrialSink& sink, protocols::SessionOptions session_options,
                SessionWindowOptions options);
  ~SessionWindow();
  SessionWindow(const SessionWindow&) = delete;
  SessionWindow& operator=(const SessionWindow&) = delete;

  // One iteration of the loop; false once the window was closed (the session, if still
  // running, is aborted) or, unattended, once the session has ended.
  bool frame();

  // The console's controls (also callable directly). Without the console on screen
  // (--no-console, or hidden with F1), Space or Enter does start().
  void start();  // acknowledge instructions / "ready", resume a pause or a device hold
  void pause();  // no further trial until start()
  void abortTrial();
  void abortSession(const std::string& reason = "aborted by the experimenter");
  void note(const std::string& text);

  const protocols::Session& session() const { return *session_; }
  bool held() const { return held_; }  // held for a lost device
  bool deviceBack() const { return held_ && !device_lost_; }
  const std::string& message() const { return overlay_.message; }
  const std::string& countdown() const { return overlay_.countdown; }
  ui::Console* console() { return console_.get(); }
  ui::SdlWindow& window() { return *window_; }
  ui::SdlWindow* consoleWindow() {
    return console_window_.get();
  }  // null: the console is in window()
  const ui::Scene* scene() const { return scene_.get(); }
  const ui::DrawList& lastDrawList() const { return list_; }
  const FrameStats& stats() const { return stats_; }
  const InputLatency& inputLatency() const { return input_latency_; }
  const ui::LatencyCheck* latencyCheck() const { return latency_check_.get(); }
  double framePeriodS() const { return period_s_; }
  double sessionTime() const;

  void captureNextFrame() { capture_ = true; }
  const ui::Image& captured() const { return captured_; }

 private:
  double sessionTimeAt(std::int64_t wall_ns) const;
  std::int64_t wallNsOf(double session_t) const;
  void handleDeviceEvents(std::int64_t now_ns);
  void runPhysics(std::int64_t now_ns, double now);
  void updateScene();
  void buildOverlay(double now);
  ui::ConsoleModel consoleModel();
  void event(const std::string& kind, const std::string& payload_json);
  double eventTime() const;
  ui::View textView() const;
  void scanInputForLatency();
  void logLatencyPatch(std::int64_t presented_ns);
  void logSoftwareLatency();
  ui::ConsoleActions drawConsoleWindow();
  void apply(const ui::ConsoleActions& a);

  // Between the session and the caller's sink: logs the software-latency estimate when the
  // session ends, before the end reaches the store.
  class EndOfSessionSink final : public protocols::TrialSink {
   public:
    EndOfSessionSink(SessionWindow& w, protocols::TrialSink& inner) : w_(w), inner_(inner) {}
    std::int64_t beginSession(const protocols::SessionInfo& s) override {
      return inner_.beginSession(s);
    }
    std::int64_t beginTrial(const protocols::TrialInfo& t) override { return inner_.beginTrial(t); }
    void sample(const sim::StepRecord& r) override { inner_.sample(r); }
    void frame(const protocols::FrameRecord& f) override { inner_.frame(f); }
    void event(const protocols::EventRecord& e) override { inner_.event(e); }
    void endTrial(const protocols::TrialResult& r) override { inner_.endTrial(r); }
    void endSession(const std::string& status) override {
      w_.logSoftwareLatency();
      inner_.endSession(status);
    }

   private:
    SessionWindow& w_;
    protocols::TrialSink& inner_;
  };

  SessionWindowOptions opt_;
  protocols::TrialSink& sink_;
  EndOfSessionSink session_sink_;
  std::string protocol_path_;
  std::string study_;
  std::unique_ptr<ui::SdlWindow> window_;
  std::unique_ptr<ui::GlRenderer> renderer_;
  std::unique_ptr<ui::SdlWindow> console_window_;     // the console's own window, if any
  std::unique_ptr<ui::GlRenderer> console_renderer_;  // clears it
  std::unique_ptr<ui::Console> console_;
  std::unique_ptr<ui::InputDevice> device_;
  std::unique_ptr<ui::LatencyCheck> latency_check_;
  InputLatency input_latency_;
  std::int64_t latency_scanned_ns_ = INT64_MIN;  // input events up to here were seen
  bool latency_logged_ = false;
  std::unique_ptr<protocols::Session> session_;
  int trials_scheduled_ = 0;  // 0 when a staircase block makes the count open

  // The scene of the current trial (remade when a trial's plant changes).
  std::unique_ptr<ui::Scene> scene_;
  std::optional<ui::FollowCamera> camera_;  // the trial's, made with scene_ (updateScene)
  const protocols::TrialInfo* scene_trial_ = nullptr;
  int scene_index_ = 0;
  std::optional<ui::TargetZone> target_;
  ui::SceneOverlay overlay_;
  ui::LiveSeries series_;

  ui::EventPump pump_;
  ui::InputTimeline timeline_;
  std::vector<ui::DeviceEvent> device_events_;
  std::vector<std::string> device_log_;
  StepScheduler scheduler_;
  const sim::Simulation* scheduled_sim_ = nullptr;  // the trial the scheduler was started for
  int trial_frames_index_ = 0;                      // ... and its index in the session
  std::int64_t trial_start_ns_ = 0;                 // wall time of its sim time 0
  FramePacer pacer_;
  FrameStats stats_;
  double period_s_;
  std::int64_t origin_ns_ = 0;  // wall time of session time 0
  std::int64_t held_ns_ = 0;    // wall time spent held, before the current hold
  std::int64_t hold_start_ns_ = 0;
  bool held_ = false;
  bool device_lost_ = false;
  double lead_ns_ = 0;
  double last_input_ = 0;
  std::int64_t trial_frames_ = 0;
  std::vector<std::string> notes_;
  ui::SessionView view_;
  ui::DrawList list_;
  bool capture_ = false;
  ui::Image captured_;
  bool quit_ = false;
};

}  // namespace balance::app
