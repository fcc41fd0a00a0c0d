#pragma once
// The one real-time loop (ARCHITECTURE.md, "The real-time loop"): a protocols::Session, the
// same object the headless runner drives, here driven frame by frame from the wall clock,
// with the subject's device, the subject view (scene and lab/subject_overlay.h) and the
// experimenter console (lab/console_view.h). `balancelab run PROTOCOL --window` runs a
// protocol's session in it; `balancelab window` a one-condition protocol of one trial
// (lab/one_trial_protocol.h); the set-up screen starts `run --window`.
//
// Time. The session owns no clock: each frame passes it session time, the wall time since the
// session began minus the time it was held (a lost device, the experimenter's Pause of the
// one-trial console). While a trial runs, the physics follows the wall clock through a
// StepScheduler started at the running phase's session time, so the session's deadlines, the
// trial's sim time and the frames all agree. The trial ends when the session says (the
// protocol's trial criteria, protocols/trial_criteria.h: the same code as headless).
//
// One frame (frame()):
//   1. drain SDL events into the device's input timeline (console events to ImGui);
//   2. device lost: hold the session (clock stopped, physics paused, `device_lost` logged);
//      back: `device_back` logged, the console offers Resume (logged `device_resume`);
//   3. session.advance(now); run the physics steps now due with the input of the latest
//      event not later than each step's start (or the script's u, or the model subject);
//   4. draw what the simulation shows at the predicted present time
//      (sim::Simulation::shownAt: the loop never handles the visual delay) with the overlay,
//      then the console;
//   5. present, log the frame (TrialSink::frame) while the trial runs, pace without vsync.
//
// Reaction trials (protocols/reaction.h) run no physics: the fixation cross during the
// countdown and the foreperiod, the stimulus from the first frame predicted to be presented at
// or after the foreperiod's end (lab/reaction_view.h); that frame's flip is the onset
// (Session::reactionFrame), and the response the first input event of the running phase with
// |u| >= kReactionThreshold or the first button press (a joystick's; choice trials: the
// buttons kLeftButton and kRightButton), whichever came first, at the event's own time
// (Session::respond), taken before and after the frame's advance so that a response drained
// with the window's end still counts. A joystick's events carry the time the joystick poller
// queued them (ui/input/joystick_stamps.h, to the microsecond, within 0.5 ms of the device's
// change); the mouse's and the keyboard's their SDL millisecond stamp (ui/input/event_clock.h:
// placed at the latest time it allows, up to 3 ms late).
//
// Latency. With a device, every frame that drained new input adds a sample of the software
// latency (lab/realtime/input_latency.h); the session's distribution is logged as one
// `software_latency` event just before the session ends (whatever ends it), so each
// windowed session in the database carries the estimate of the setup it ran on.
//
// Device events go to the same sink as the session's, with the session's time convention:
// the trial's sim time while a trial is recorded, session time between trials.
//
// Seam: the physics steps of a frame are the loop's own (stepFrame()); when the one trial
// runner ("step until the end into this sink", protocols/) lands, its single step is what
// stepFrame() calls per due step.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lab/console_view.h"
#include "lab/hold.h"
#include "lab/identify_worker.h"
#include "lab/realtime/frame_pacer.h"
#include "lab/realtime/frame_stats.h"
#include "lab/realtime/input_latency.h"
#include "lab/realtime/step_scheduler.h"
#include "protocols/protocol.h"
#include "protocols/script_input.h"
#include "protocols/session.h"
#include "ui/console.h"
#include "ui/follow_camera.h"
#include "ui/gl/gl_renderer.h"
#include "ui/input/event_pump.h"
#include "ui/input/gamepad_input.h"
#include "ui/input/joystick_poller.h"
#include "ui/input/mouse_input.h"
#include "ui/latency_check.h"
#include "ui/panels/live_series.h"
#include "ui/scene.h"
#include "ui/sdl_window.h"

namespace balance::lab {

// A device's response in a reaction trial: |u| at or past this (half deflection), as the input
// script's (protocols/script_input.h).
inline constexpr double kReactionThreshold = 0.5;
// A joystick button's response in a choice reaction trial: the controller's a button (a
// joystick's button 0, e.g. SDL's virtual controller's) is left, b (button 1) right, and
// the others are not responses. In a simple trial any button responds.
inline constexpr int kLeftButton = SDL_CONTROLLER_BUTTON_A;
inline constexpr int kRightButton = SDL_CONTROLLER_BUTTON_B;

struct SessionLoopOptions {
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
  // Instructions and trials start without the experimenter's Start (demos, tests, the one
  // trial of `balancelab window`). Otherwise the experimenter starts each block's
  // instructions and each trial.
  bool auto_start = false;
  // frame() returns false once the session has ended (else the window stays until closed).
  bool close_at_end = false;
  // The one-trial console of `balancelab window` (Pause holds the running trial, Resume,
  // Restart = abort and run it again, Quit) instead of the session's panel.
  bool one_trial_console = false;
  // A zone drawn under the plant instead of the protocol's (`window --target`).
  std::optional<ui::TargetZone> target;
  // Latency-check mode (ui/latency_check.h): the corner patch flips when the device's input
  // crosses this threshold; every flip is logged (`latency_patch`). Needs a device input.
  std::optional<double> latency_threshold;
  // The console's stability-chart panel (lab/identify_worker.h): each finished trial
  // identified on a thread of its own and placed on its condition's chart. Only with the
  // session's console.
  bool chart_panel = true;
};

// What one frame did (tests, `window --bench`).
struct FrameReport {
  std::int64_t index = 0;
  int steps = 0;                   // physics steps run this frame
  bool running = false;            // a trial's physics ran (the frame was logged)
  double shown_state_t = 0;        // s, sim time of the state shown
  double wanted_state_t = 0;       // s, (predicted present time - visual delay) in sim time
  double predicted_present_s = 0;  // s since the trial's start (wall), before rendering
  double predicted_present_t = 0;  // s, the same instant in sim time
  double present_s = 0;            // s since the trial's start (wall)
  bool dropped = false;
};

class SessionLoop {
 public:
  // Opens the window, fills the display fields of `info`, makes the session and begins it.
  // Throws std::runtime_error (no display, no GL 3.3), protocols::SessionError.
  SessionLoop(const protocols::Protocol& protocol, protocols::SessionInfo info,
              protocols::TrialSink& sink, protocols::SessionOptions session_options,
              SessionLoopOptions options);
  ~SessionLoop();
  SessionLoop(const SessionLoop&) = delete;
  SessionLoop& operator=(const SessionLoop&) = delete;

  // One iteration of the loop; false once the window was closed (the session, if still
  // running, is aborted by the destructor) or, with close_at_end, once the session has ended.
  bool frame();

  // The console's controls (also callable directly). Without the console on screen
  // (--no-console, or hidden with F1), Space or Enter does start().
  void start();      // acknowledge instructions / "ready", resume a pause or a hold
  void pause();      // no further trial until start()
  void holdTrial();  // one-trial console: hold the running trial until start()
  void abortTrial();
  void abortSession(const std::string& reason = "aborted by the experimenter");
  void note(const std::string& text);

  const protocols::Session& session() const { return *session_; }
  Hold hold() const { return hold_; }
  bool held() const { return hold_ != Hold::None; }
  bool deviceBack() const { return hold_ == Hold::DeviceBack; }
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
  const StepScheduler& scheduler() const { return scheduler_; }
  const InputLatency& inputLatency() const { return input_latency_; }
  const ui::LatencyCheck* latencyCheck() const { return latency_check_.get(); }
  const ui::InputDevice* device() const { return device_.get(); }
  // The joystick poller (input "joystick"), else null.
  const ui::JoystickPoller* joystickPoller() const { return joystick_poller_.get(); }
  double framePeriodS() const { return period_s_; }
  double sessionTime() const;
  const FrameReport& lastFrame() const { return last_; }
  std::int64_t stepsRun() const { return steps_run_; }  // every trial's physics steps
  int resyncs() const { return resyncs_ + scheduler_.resyncs(); }
  // Per frame of a running trial: how far the state shown was behind the state wanted (ms):
  // nonzero only when the visual delay is shorter than the frame's lead (the future is not
  // known) or the loop stalled past its catch-up budget.
  const std::vector<float>& delayShortfallsMs() const { return shortfalls_ms_; }
  // The current reaction trial's stimulus frame: its presentation (steady_clock ns, the flip),
  // once presented; reset when the next reaction trial's running phase begins.
  std::optional<std::int64_t> stimulusPresentedNs() const { return reaction_onset_ns_; }
  // The index (in the session) of the reaction trial stimulusPresentedNs() belongs to.
  int reactionTrialIndex() const { return reaction_trial_; }
  // The console's view model as this frame would draw it.
  const ui::ConsoleModel& consoleModel();

  void captureNextFrame() { capture_ = true; }
  const ui::Image& captured() const { return captured_; }

 private:
  void open(const protocols::Protocol& protocol, protocols::SessionInfo info,
            protocols::SessionOptions session_options);
  void closeAll();
  double sessionTimeAt(std::int64_t wall_ns) const;
  std::int64_t wallNsOf(double session_t) const;
  void warmUp();
  void beginHold(Hold why, std::int64_t now_ns);
  void endHold(std::int64_t now_ns);
  void handleDeviceEvents(std::int64_t now_ns);
  void runPhysics(std::int64_t now_ns, double now);
  void takeReactionResponse();
  int stepFrame(std::int64_t now_ns);
  void updateScene();
  ui::View drawSubjectView(std::int64_t start_ns, bool running);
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
    EndOfSessionSink(SessionLoop& w, protocols::TrialSink& inner) : w_(w), inner_(inner) {}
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
    SessionLoop& w_;
    protocols::TrialSink& inner_;
  };

  SessionLoopOptions opt_;
  protocols::TrialSink& sink_;
  EndOfSessionSink session_sink_;
  LoopFacts facts_;  // the console's: the protocol, the study, the input
  std::unique_ptr<ui::SdlWindow> window_;
  std::unique_ptr<ui::GlRenderer> renderer_;
  std::unique_ptr<ui::SdlWindow> console_window_;     // the console's own window, if any
  std::unique_ptr<ui::GlRenderer> console_renderer_;  // clears it
  std::unique_ptr<ui::Console> console_;
  ConsoleView console_view_;
  std::unique_ptr<ui::InputDevice> device_;
  // A joystick's reports stamped as they arrive, not at the frame's pump (issue 18).
  std::unique_ptr<ui::JoystickPoller> joystick_poller_;
  std::unique_ptr<ui::LatencyCheck> latency_check_;
  InputLatency input_latency_;
  std::int64_t latency_scanned_ns_ = INT64_MIN;  // input events up to here were seen
  bool latency_logged_ = false;
  // The chart panel's (before session_: the session's sink chain ends in them, and the
  // session is destroyed first).
  std::unique_ptr<IdentifyWorker> identify_;
  std::unique_ptr<CaptureSink> capture_sink_;
  ui::StabilityChartView chart_view_;
  std::uint64_t chart_generation_ = 0;
  std::unique_ptr<protocols::Session> session_;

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
  std::vector<ui::ButtonPress> presses_;  // the device's, kept for a reaction trial's response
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
  Hold hold_ = Hold::None;
  double lead_ns_ = 0;
  double last_input_ = 0;
  std::int64_t trial_frames_ = 0;
  std::int64_t steps_run_ = 0;
  int resyncs_ = 0;  // of the trials before the current one
  std::vector<float> shortfalls_ms_;
  FrameReport last_;
  std::vector<std::string> notes_;
  ui::DrawList list_;
  bool capture_ = false;
  ui::Image captured_;
  bool quit_ = false;
  // Reaction trials: the one whose running phase is set up, its onset's flip, whether this
  // frame drew the stimulus.
  int reaction_trial_ = -1;
  std::optional<std::int64_t> reaction_onset_ns_;
  bool stimulus_drawn_ = false;
};

// Frames until the window is closed, `max_frames` are done (0: no limit), the session has
// ended (close_at_end) or `stop_requested` (SIGINT: the session is aborted); a session still
// open then is aborted ("window closed"). `screenshot`: the last frame as PNG.
struct FrameRun {
  long long max_frames = 0;
  std::string screenshot;
  std::function<bool()> stop_requested;
};
void runFrames(SessionLoop& loop, const FrameRun& run);

}  // namespace balance::lab
