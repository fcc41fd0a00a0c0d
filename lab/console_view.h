#pragma once
// The experimenter console's view model (ui/console_model.h) from the session and what the
// loop knows besides it (its hold, the device, the frame timing, the live series). Two
// panels: a protocol session's (phase, status, trial list, notes, Start / Pause / Abort;
// `run --window`), or the one-trial panel of `balancelab window` (status, Pause / Resume,
// Restart, Quit). The wording of every status line is here.

#include <string>
#include <vector>

#include "lab/hold.h"
#include "protocols/session.h"
#include "ui/console_model.h"
#include "ui/input/input_device.h"

namespace balance::lab {

// What the loop knows besides the session.
struct LoopFacts {
  std::string protocol_path;
  std::string study;  // "name vVERSION"
  int trials_scheduled = 0;
  bool one_trial = false;  // the one-trial panel (balancelab window), not the session's
  Hold hold = Hold::None;
  std::string input;                        // model, script, joystick, ...
  const ui::InputDevice* device = nullptr;  // null for model and script
  double last_input = 0;                    // u of the newest step (model, script)
  const std::vector<std::string>* device_log = nullptr;
  const std::vector<std::string>* notes = nullptr;
  ui::TimingView timing;
  const ui::LiveSeries* series = nullptr;         // shown while a trial's physics exists
  const ui::StabilityChartView* chart = nullptr;  // the chart panel's, if it is on
};

class ConsoleView {
 public:
  // The model for this frame; it points into this object (valid until the next build).
  const ui::ConsoleModel& build(const protocols::Session& s, const LoopFacts& f);

  // The one-trial panel's status line: "running", "paused", "paused: device lost",
  // "device back: press Resume", "fell: ball left the beam", ...
  static std::string oneTrialStatus(const protocols::Session& s, Hold hold);

 private:
  void buildSession(const protocols::Session& s, const LoopFacts& f);
  void buildOneTrial(const protocols::Session& s, const LoopFacts& f);

  ui::SessionView session_;
  ui::ConsoleModel model_;
};

}  // namespace balance::lab
