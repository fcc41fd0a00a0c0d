#pragma once
// The windowed application skeleton (issue 6, phase 1): one trial rendered in an SDL window
// in real time, driven by a device (mouse, joystick, keyboard) or the model subject, with
// the experimenter console over it. Protocols and sessions come in phase 2.
//
// One frame of the loop (frame()):
//   1. drain SDL events (timestamps on the steady clock) into the device's input timeline;
//   2. run the physics steps now due (StepScheduler: fixed dt, bounded catch-up), each with
//      the input of the latest event not later than the step's start;
//   3. draw the state at (predicted present time - visual delay), read from the history
//      (Simulation::displayedAt), plus the latency-check patch and the console;
//   4. present, stamp the present time, log the frame (TrialSink::frame), count drops;
//   5. without vsync, sleep until the pacer's next deadline.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/realtime/frame_pacer.h"
#include "app/realtime/frame_stats.h"
#include "app/realtime/step_scheduler.h"
#include "protocols/trial_sink.h"
#include "sim/simulation.h"
#include "sim/trial_config.h"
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

struct WindowAppOptions {
  sim::TrialConfig trial;
  std::string input = "model";  // model | mouse | mouse-relative | joystick | keyboard
  ui::GamepadConfig gamepad;
  ui::MouseConfig mouse;
  ui::WindowConfig window;
  bool console = true;
  std::optional<double> latency_threshold;  // latency-check mode: flash above this input
  std::optional<ui::TargetZone> target;
  double pacing_hz = 0;                  // 0: the display's refresh rate, else 60 Hz
  protocols::TrialSink* sink = nullptr;  // where samples, frames and events go (optional)
};

// What one frame did (for tests and the bench).
struct FrameReport {
  std::int64_t index = 0;
  int steps = 0;                   // physics steps run this frame
  double shown_state_t = 0;        // s, sim time of the state shown
  double wanted_state_t = 0;       // s, (predicted present time - visual delay) in sim time
  double predicted_present_s = 0;  // s since the trial's start (wall), before rendering
  double predicted_present_t = 0;  // s, the same instant in sim time
  double present_s = 0;            // s since the trial's start (wall)
  bool dropped = false;
};

class WindowApp {
 public:
  // Opens the window. Throws std::runtime_error (no display, no GL 3.3) or sim::SpecError.
  explicit WindowApp(WindowAppOptions options);
  ~WindowApp();
  WindowApp(const WindowApp&) = delete;
  WindowApp& operator=(const WindowApp&) = delete;

  // One iteration of the loop; false once the window was closed or Quit pressed.
  bool frame();
  void pause();
  void resume();
  void restart();

  const sim::Simulation& simulation() const { return *sim_; }
  const FrameStats& stats() const { return stats_; }
  const StepScheduler& scheduler() const { return scheduler_; }
  ui::Console* console() { return console_.get(); }
  ui::SdlWindow& window() { return *window_; }
  const ui::Scene& scene() const { return *scene_; }
  const ui::LatencyCheck* latencyCheck() const { return latency_.get(); }
  const ui::InputDevice* device() const { return device_.get(); }
  const FrameReport& lastFrame() const { return last_; }
  const ui::DrawList& lastDrawList() const { return list_; }
  bool paused() const { return scheduler_.paused(); }
  const std::string& status() const { return status_; }
  double framePeriodS() const { return period_s_; }
  // Largest shortfall so far of the state shown behind the state wanted (s): nonzero only
  // when the visual delay is shorter than the frame's lead (the future is not known).
  double maxDelayShortfallS() const { return max_shortfall_s_; }
  // Per running frame: how far the state shown was behind the state wanted (ms).
  const std::vector<float>& delayShortfallsMs() const { return shortfalls_ms_; }

  // The next frame is read back before it is presented (glReadPixels of the back buffer).
  void captureNextFrame() { capture_ = true; }
  const ui::Image& captured() const { return captured_; }

 private:
  void warmUp();
  void startTrial(std::int64_t now_ns);
  void endTrial(const std::string& outcome, const std::string& reason);
  void handleDeviceEvents(std::int64_t now_ns);
  void runPhysics(std::int64_t now_ns);
  ui::ConsoleModel consoleModel() const;
  void event(const std::string& kind, const std::string& payload_json = "{}");

  WindowAppOptions opt_;
  sim::ResolvedTrial resolved_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<ui::SdlWindow> window_;
  std::unique_ptr<ui::GlRenderer> renderer_;
  std::unique_ptr<ui::Console> console_;
  std::unique_ptr<ui::Scene> scene_;
  std::optional<ui::FollowCamera> camera_;  // the trial's (startTrial)
  std::unique_ptr<ui::InputDevice> device_;
  std::unique_ptr<ui::LatencyCheck> latency_;
  ui::EventPump pump_;
  ui::InputTimeline timeline_;
  std::vector<ui::DeviceEvent> device_events_;
  std::vector<std::string> device_log_;
  ui::LiveSeries series_;
  ui::DrawList list_;
  StepScheduler scheduler_;
  FramePacer pacer_;
  FrameStats stats_;
  double period_s_;
  bool model_;
  bool trial_open_ = false;
  bool trial_over_ = false;
  bool device_lost_ = false;
  int trial_index_ = 0;
  std::int64_t trial_start_ns_ = 0;
  double lead_ns_ = 0;     // smoothed frame start -> presentation
  double last_input_ = 0;  // u of the newest physics step
  double max_shortfall_s_ = 0;
  std::vector<float> shortfalls_ms_;
  std::string status_;
  FrameReport last_;
  bool capture_ = false;
  ui::Image captured_;
  bool quit_ = false;
};

}  // namespace balance::app
