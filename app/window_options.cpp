#include "app/window_options.h"

#include <CLI/CLI.hpp>

#include "app/cli_util.h"
#include "app/size_option.h"
#include "lab/session_loop.h"

namespace balance::app {

void addWindowOptions(CLI::App& cmd, WindowOptions& w, const std::string& scope) {
  cmd.add_option("--axis", w.axis,
                 scope + "joystick axis (leftx, lefty, rightx, righty, lefttrigger, righttrigger)")
      ->capture_default_str();
  cmd.add_flag("--invert", w.invert, scope + "invert the joystick axis");
  cmd.add_option("--dead-zone", w.dead_zone, scope + "joystick dead zone (fraction of the range)")
      ->capture_default_str();
  cmd.add_option("--mouse-span", w.mouse_span, scope + "mouse travel (px) from u = -1 to u = +1")
      ->capture_default_str();
  cmd.add_option("--size", w.size, scope + "size WxH (px)")->capture_default_str();
  cmd.add_flag("--fullscreen", w.fullscreen, scope + "full screen on --display");
  cmd.add_option("--display", w.display, scope + "display (monitor) index")->capture_default_str();
  cmd.add_flag("--no-console", w.no_console, scope + "the subject's view only");
  cmd.add_flag("--no-chart-panel", w.no_chart_panel,
               scope + "no stability-chart panel (no identification after each trial)");
  cmd.add_option("--pace", w.pace,
                 scope + "frame rate (Hz) without vsync (0: the display's refresh rate, else 60)")
      ->capture_default_str();
  cmd.add_option("--latency-check", w.latency_check,
                 scope +
                     "latency-check mode: the bottom-left patch is white while the device's "
                     "input u is above this threshold (for a photodiode or a camera); every flip "
                     "is logged as a latency_patch event");
}

void applyWindowOptions(const WindowOptions& w, const std::string& input,
                        lab::SessionLoopOptions& o) {
  o.input = input.rfind("script:", 0) == 0 ? "script" : input;
  o.gamepad.axis = w.axis;
  o.gamepad.calibration.invert = w.invert;
  o.gamepad.calibration.dead_zone = parseNumber(w.dead_zone, "--dead-zone");
  if (o.gamepad.calibration.dead_zone < 0 || o.gamepad.calibration.dead_zone >= 1) {
    throw UsageError("--dead-zone", "must be in [0, 1)");
  }
  o.mouse.span_px = parseNumber(w.mouse_span, "--mouse-span");
  if (o.mouse.span_px <= 0) throw UsageError("--mouse-span", "must be > 0 px");
  const PixelSize size = parsePixelSize(w.size, "--size");
  o.window.width = size.width;
  o.window.height = size.height;
  o.window.fullscreen = w.fullscreen;
  o.window.display = static_cast<int>(parseCount(w.display, "--display"));
  o.console = !w.no_console;
  o.chart_panel = !w.no_chart_panel;
  o.pacing_hz = parseNumber(w.pace, "--pace");
  if (o.pacing_hz < 0 || o.pacing_hz > 1000) throw UsageError("--pace", "must be in [0, 1000] Hz");
  if (!w.latency_check.empty()) {
    if (o.input == "model" || o.input == "script") {
      throw UsageError("--latency-check",
                       "flashes on the device's input: give --input joystick, "
                       "mouse, mouse-relative or keyboard");
    }
    const double u = parseNumber(w.latency_check, "--latency-check");
    if (!(u > -1 && u < 1)) throw UsageError("--latency-check", "must be in (-1, 1) (input units)");
    o.latency_threshold = u;
  }
}

}  // namespace balance::app
