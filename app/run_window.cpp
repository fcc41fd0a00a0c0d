#include "app/run_window.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <string_view>

#include "app/cli_util.h"
#include "app/frame_sink.h"
#include "app/session_window.h"
#include "app/size_option.h"
#include "ui/image.h"

namespace balance::app {

void addRunWindowOptions(CLI::App& cmd, RunWindowArgs& w) {
  cmd.add_flag("--window", w.window,
               "run the session in a window in real time, with the subject view and the "
               "experimenter console (F1 hides it); --input may then also be joystick, mouse, "
               "mouse-relative or keyboard");
  cmd.add_option("--axis", w.axis,
                 "window: joystick axis (leftx, lefty, rightx, righty, lefttrigger, righttrigger)")
      ->capture_default_str();
  cmd.add_flag("--invert", w.invert, "window: invert the joystick axis");
  cmd.add_option("--dead-zone", w.dead_zone, "window: joystick dead zone (fraction of the range)")
      ->capture_default_str();
  cmd.add_option("--mouse-span", w.mouse_span, "window: mouse travel (px) from u = -1 to u = +1")
      ->capture_default_str();
  cmd.add_option("--size", w.size, "window: size WxH (px)")->capture_default_str();
  cmd.add_flag("--fullscreen", w.fullscreen, "window: full screen on --display");
  cmd.add_option("--display", w.display, "window: display (monitor) index")->capture_default_str();
  cmd.add_flag("--no-console", w.no_console, "window: the subject's view only");
  cmd.add_option("--console-display", w.console_display,
                 "window: the experimenter console in a window of its own on this display "
                 "(a second monitor), not over the subject's scene");
  cmd.add_option("--console-size", w.console_size, "window: the console window's size WxH (px)")
      ->capture_default_str();
  cmd.add_option("--pace", w.pace,
                 "window: frame rate (Hz) without vsync (0: the display's refresh rate, else 60)")
      ->capture_default_str();
  cmd.add_flag("--unattended", w.unattended,
               "window: instructions and trials start without the experimenter's Start, and the "
               "window closes when the session ends (demos, tests)");
  cmd.add_option("--max-frames", w.max_frames,
                 "window: close after this many frames (0 = until closed)")
      ->capture_default_str();
  cmd.add_option("--screenshot", w.screenshot, "window: write the last frame as PNG");
  cmd.add_option("--latency-check", w.latency_check,
                 "window: latency-check mode: the bottom-left patch is white while the device's "
                 "input u is above this threshold (for a photodiode or a camera); every flip is "
                 "logged as a latency_patch event");
  cmd.add_option("--frames", w.frames_dir,
                 "headless: write PNG frames of every trial as the subject would have seen them "
                 "into DIR/trial_NNNN/ (as `balancelab render --db`)");
  cmd.add_option("--frames-fps", w.frames_fps, "with --frames: frames per second of sim time")
      ->capture_default_str();
  cmd.add_option("--frames-size", w.frames_size, "with --frames: frame size WxH (px)")
      ->capture_default_str();
}

std::unique_ptr<protocols::TrialSink> makeFrameSink(const RunWindowArgs& w,
                                                    protocols::TrialSink& inner) {
  if (w.frames_dir.empty()) return nullptr;
  FrameRendererOptions o;
  o.fps = parseNumber(w.frames_fps, "--frames-fps");
  o.size = parsePixelSize(w.frames_size, "--frames-size");
  return std::make_unique<FrameSink>(inner, w.frames_dir, o);
}

void setFrameSinkSession(protocols::TrialSink& frame_sink, const protocols::Session* s) {
  static_cast<FrameSink&>(frame_sink).setSession(s);
}

void checkRunWindowArgs(const RunWindowArgs& w, const std::string& input) {
  if (!w.frames_dir.empty()) {
    if (w.window) {
      throw UsageError("--frames",
                       "is for headless sessions; the window's frames are logged in "
                       "the frames table (render them with `balancelab render --db`)");
    }
    const double fps = parseNumber(w.frames_fps, "--frames-fps");
    if (fps <= 0 || fps > 1000) throw UsageError("--frames-fps", "must be in (0, 1000]");
    parsePixelSize(w.frames_size, "--frames-size");
  }
  if (!w.window) {
    if (!w.latency_check.empty()) {
      throw UsageError("--latency-check",
                       "needs the windowed session (--window) and a device "
                       "input (--input joystick, mouse, keyboard)");
    }
    return;
  }
  const std::array<std::string_view, 5> devices{"model", "mouse", "mouse-relative", "joystick",
                                                "keyboard"};
  if (std::find(devices.begin(), devices.end(), input) == devices.end() &&
      input.rfind("script:", 0) != 0) {
    throw UsageError("--input", "'" + input +
                                    "' is not one of model, script:FILE, joystick, mouse, "
                                    "mouse-relative, keyboard");
  }
  const double dz = parseNumber(w.dead_zone, "--dead-zone");
  if (dz < 0 || dz >= 1) throw UsageError("--dead-zone", "must be in [0, 1)");
  if (parseNumber(w.mouse_span, "--mouse-span") <= 0) {
    throw UsageError("--mouse-span", "must be > 0 px");
  }
  parsePixelSize(w.size, "--size");
  parseCount(w.display, "--display");
  if (!w.console_display.empty()) {
    if (w.no_console) {
      throw UsageError("--console-display",
                       "asks for the console; --no-console for none: give one");
    }
    parseCount(w.console_display, "--console-display");
    parsePixelSize(w.console_size, "--console-size");
  }
  const double pace = parseNumber(w.pace, "--pace");
  if (pace < 0 || pace > 1000) throw UsageError("--pace", "must be in [0, 1000] Hz");
  parseCount(w.max_frames, "--max-frames");
  if (!w.latency_check.empty()) {
    if (input == "model" || input.rfind("script:", 0) == 0) {
      throw UsageError("--latency-check",
                       "flashes on the device's input: give --input joystick, "
                       "mouse, mouse-relative or keyboard");
    }
    const double u = parseNumber(w.latency_check, "--latency-check");
    if (!(u > -1 && u < 1)) throw UsageError("--latency-check", "must be in (-1, 1) (input units)");
  }
}

std::unique_ptr<SessionWindow> openRunWindow(const protocols::Protocol& protocol,
                                             protocols::SessionInfo info,
                                             protocols::TrialSink& sink,
                                             protocols::SessionOptions options,
                                             const protocols::InputScript* script,
                                             const std::string& input, const RunWindowArgs& w) {
  SessionWindowOptions o;
  o.input = input.rfind("script:", 0) == 0 ? "script" : input;
  o.script = script;
  o.gamepad.axis = w.axis;
  o.gamepad.calibration.invert = w.invert;
  o.gamepad.calibration.dead_zone = parseNumber(w.dead_zone, "--dead-zone");
  o.mouse.span_px = parseNumber(w.mouse_span, "--mouse-span");
  const PixelSize size = parsePixelSize(w.size, "--size");
  o.window.width = size.width;
  o.window.height = size.height;
  o.window.fullscreen = w.fullscreen;
  o.window.display = static_cast<int>(parseCount(w.display, "--display"));
  o.window.title = "balancelab: " + protocol.study.name + ", subject " + info.subject;
  o.console = !w.no_console;
  if (!w.console_display.empty()) {
    o.console_window = true;
    o.console_config.display = static_cast<int>(parseCount(w.console_display, "--console-display"));
    const PixelSize cs = parsePixelSize(w.console_size, "--console-size");
    o.console_config.width = cs.width;
    o.console_config.height = cs.height;
  }
  o.pacing_hz = parseNumber(w.pace, "--pace");
  o.unattended = w.unattended;
  if (!w.latency_check.empty())
    o.latency_threshold = parseNumber(w.latency_check, "--latency-check");
  return std::make_unique<SessionWindow>(protocol, std::move(info), sink, std::move(options), o);
}

void runWindowLoop(SessionWindow& win, const RunWindowArgs& w,
                   const std::function<bool()>& stop_requested) {
  const long long max_frames = static_cast<long long>(parseCount(w.max_frames, "--max-frames"));
  for (long long n = 0; max_frames == 0 || n < max_frames; ++n) {
    if (stop_requested && stop_requested()) {
      win.abortSession("stopped (interrupt)");
      break;
    }
    if (!w.screenshot.empty() && max_frames > 0 && n == max_frames - 1) win.captureNextFrame();
    if (!win.frame()) {
      break;
    }
  }
  if (!win.session().finished()) win.abortSession("window closed");
  if (!w.screenshot.empty()) {
    if (win.captured().rgba.empty()) {
      win.captureNextFrame();
      win.frame();
    }
    ui::writePng(w.screenshot, win.captured());
  }
}

const protocols::Session& windowSession(const SessionWindow& win) {
  return win.session();
}

}  // namespace balance::app
