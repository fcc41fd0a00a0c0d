#pragma once
// What the experimenter console shows (filled by the app every frame) and what its controls
// ask for. Plain data: the panels (ui/panels/*.cpp) draw it; ui/ never sees the app's loop.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ui/panels/live_series.h"

namespace balance::ui {

struct TrialView {
  std::string plant;  // "ball-beam", ...
  std::string actuation;
  std::string input_source;  // "model", "joystick", ...
  double sim_time_s = 0;
  double visual_delay_s = 0;
  std::string status;  // "running", "paused", "fell: ball left the beam", ...
  bool paused = false;
  bool can_resume = false;  // false while the device is lost or after a fall
};

struct DeviceView {
  std::string kind;  // "joystick", "mouse", "keyboard", "model"
  std::string name;
  std::string id;
  std::string state;             // "connected", "lost", "waiting"
  double input = 0;              // current normalized input u
  std::vector<std::string> log;  // recent device events, newest last
};

struct TimingView {
  std::int64_t frames = 0;
  std::int64_t dropped = 0;  // intervals > 1.5 periods
  double period_ms = 0;      // the target frame period
  bool vsync = false;        // false: the loop paces frames itself
  double last_interval_ms = 0;
  double cpu_p50_ms = 0, cpu_p99_ms = 0;  // loop CPU per frame, recent frames
  double lead_ms = 0;                     // frame start to presentation (predicted)
  int resyncs = 0;                        // physics re-synchronisations after stalls
  std::span<const float> recent_intervals_ms;
};

// A protocol session (balancelab run --window): what the session panel shows.
struct SessionTrialRow {
  int index = 0;      // 1-based in the session
  std::string block;  // block name
  std::string condition;
  bool practice = false;
  int attempt = 0;      // 0 as scheduled, 1, 2... when repeated after an abort
  std::string outcome;  // fell, succeeded, timed_out, aborted
  double survival_s = 0;
};

struct SessionView {
  std::string protocol;  // path as given
  std::string study;     // name and version
  std::string subject;
  std::uint64_t seed = 0;
  std::string phase;        // "instructions", "trial 3 of 20: running", "paused", ...
  std::string status;       // one line of what the session waits for
  std::string start_label;  // "Start", "Continue", "Resume" (empty: nothing to start)
  bool can_start = false;   // acknowledge (instructions, ready) or resume
  bool can_pause = false;   // pause before the next trial
  bool pause_pending = false;
  bool can_abort_trial = false;
  bool can_abort_session = false;
  bool finished = false;
  std::vector<SessionTrialRow> trials;  // finished trials, in order
  std::vector<std::string> notes;       // notes logged so far, newest last
};

// The stability-chart panel (issue 12): the subject's identified points on the chart of the
// current condition, computed after each trial on a thread of its own (lab/identify_worker.h).
struct ChartPointView {
  int trial = 0;  // 1-based in the session
  double x = 0, y = 0;
  // The 95 % bootstrap intervals of the two gains (NaN: none), drawn as the point's region.
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
};

struct StabilityChartView {
  std::string title;   // "ball-beam, angle: trial 3, tau_s 0.214 s"
  std::string status;  // "identifying trial 4 ...", "trial 2: too short: ...", ""
  std::string x_label, y_label;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  int nx = 0, ny = 0;
  // Roots right of the axis at nx x ny grid points from (x_lo, y_lo) to (x_hi, y_hi),
  // both ends included, row-major (y outer).
  std::vector<int> unstable;
  std::vector<ChartPointView> points;  // this condition's trials, oldest first
};

struct ConsoleModel {
  TrialView trial;
  const SessionView* session = nullptr;  // set: the session panel replaces the trial panel
  DeviceView device;
  TimingView timing;
  const LiveSeries* series = nullptr;         // displayed state, input, mv
  const StabilityChartView* chart = nullptr;  // set: the stability-chart panel is drawn
};

struct ConsoleActions {
  bool pause = false;
  bool resume = false;
  bool restart = false;
  bool quit = false;
  // Session panel (balancelab run --window):
  bool start = false;  // acknowledge / resume
  bool abort_trial = false;
  bool abort_session = false;
  std::string note;  // a note to log (non-empty when "Log note" was pressed)
};

// A control's rectangle on screen (px, window coordinates), recorded each frame so tests can
// click it.
struct ControlRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float cx() const { return 0.5f * (x0 + x1); }
  float cy() const { return 0.5f * (y0 + y1); }
};

}  // namespace balance::ui
