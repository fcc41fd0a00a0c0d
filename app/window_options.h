#pragma once
// The window and device options `balancelab window` and `balancelab run --window` share
// (--axis, --invert, --dead-zone, --mouse-span, --size, --fullscreen, --display,
// --no-console, --pace, --latency-check): registered, checked and turned into the real-time
// loop's options (lab/session_loop.h) in one place. The struct is plain text, so `run`'s
// arguments carry it in any build; the functions are built with BALANCE_BUILD_UI only.

#include <string>

namespace CLI {
class App;
}
namespace balance::lab {
struct SessionLoopOptions;
}

namespace balance::app {

struct WindowOptions {
  std::string axis = "leftx";
  bool invert = false;
  std::string dead_zone = "0";
  std::string mouse_span = "800";
  std::string size = "1280x720";
  bool fullscreen = false;
  std::string display = "0";
  bool no_console = false;
  bool no_chart_panel = false;
  std::string pace = "0";
  std::string latency_check;  // threshold u: the latency-check patch (empty: off)
};

// Registers them on `cmd`; `scope` starts each help text ("window: " for `run`'s).
void addWindowOptions(CLI::App& cmd, WindowOptions& w, const std::string& scope);

// Checks them for `input` (model, script or a device: joystick, mouse, mouse-relative,
// keyboard) and sets the loop's device, window, console, pacing and latency check in `o`.
// Throws UsageError naming the option.
void applyWindowOptions(const WindowOptions& w, const std::string& input,
                        lab::SessionLoopOptions& o);

}  // namespace balance::app
