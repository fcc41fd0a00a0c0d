// balancelab window: one trial in a window, in real time (issue 6, phase 1 skeleton of the
// lab application; sessions and protocols come with `balancelab run --window`).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/size_option.h"
#include "app/trial_options.h"
#include "app/window_app.h"
#include "sim/spec_error.h"
#include "ui/image.h"

namespace balance::app {

namespace {

struct WindowArgs {
  TrialOptions trial;
  std::string input = "model";
  std::string axis = "leftx";
  bool invert = false;
  std::string dead_zone = "0";
  std::string mouse_span = "800";
  std::string size = "1280x720";
  bool fullscreen = false;
  std::string display = "0";
  bool no_console = false;
  std::string latency_check;
  std::string target;
  std::string frames = "0";
  std::string screenshot;
  std::string pace = "0";
  bool bench = false;
};

nlohmann::ordered_json distributionJson(const Distribution& d) {
  return {{"mean", d.mean}, {"p50", d.p50}, {"p95", d.p95},
          {"p99", d.p99},   {"max", d.max}, {"min", d.min}};
}

int runWindow(const WindowArgs& a) {
  WindowAppOptions o;
  o.trial = buildTrialConfig(a.trial);
  o.input = a.input;
  o.gamepad.axis = a.axis;
  o.gamepad.calibration.invert = a.invert;
  o.gamepad.calibration.dead_zone = parseNumber(a.dead_zone, "--dead-zone");
  if (o.gamepad.calibration.dead_zone < 0 || o.gamepad.calibration.dead_zone >= 1) {
    throw UsageError("--dead-zone", "must be in [0, 1)");
  }
  o.mouse.span_px = parseNumber(a.mouse_span, "--mouse-span");
  if (o.mouse.span_px <= 0) throw UsageError("--mouse-span", "must be > 0 px");
  const PixelSize size = parsePixelSize(a.size, "--size");
  o.window.width = size.width;
  o.window.height = size.height;
  o.window.fullscreen = a.fullscreen;
  o.window.display = static_cast<int>(parseCount(a.display, "--display"));
  o.console = !a.no_console;
  if (!a.latency_check.empty())
    o.latency_threshold = parseNumber(a.latency_check, "--latency-check");
  if (!a.target.empty()) {
    const std::size_t c = a.target.find(',');
    if (c == std::string::npos) throw UsageError("--target", "give LO,HI (e.g. -0.1,0.1)");
    o.target = ui::TargetZone{parseNumber(a.target.substr(0, c), "--target"),
                              parseNumber(a.target.substr(c + 1), "--target")};
  }
  o.pacing_hz = parseNumber(a.pace, "--pace");
  if (o.pacing_hz < 0 || o.pacing_hz > 1000) throw UsageError("--pace", "must be in [0, 1000] Hz");
  const long long frames = static_cast<long long>(parseCount(a.frames, "--frames"));
  const std::array<std::string_view, 5> inputs{"model", "mouse", "mouse-relative", "joystick",
                                               "keyboard"};
  if (std::find(inputs.begin(), inputs.end(), a.input) == inputs.end()) {
    throw UsageError("--input", "'" + a.input +
                                    "' is not one of model, mouse, mouse-relative, "
                                    "joystick, keyboard");
  }

  std::unique_ptr<WindowApp> app;
  try {
    app = std::make_unique<WindowApp>(o);
  } catch (const sim::SpecError&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "balancelab window: " << e.what() << '\n';
    return 1;
  }
  long long n = 0;
  while (frames == 0 || n < frames) {
    if (!a.screenshot.empty() && frames > 0 && n == frames - 1) app->captureNextFrame();
    const bool go = app->frame();
    ++n;
    if (!go) break;
  }
  if (!a.screenshot.empty() && !app->captured().rgba.empty()) {
    ui::writePng(a.screenshot, app->captured());
  }
  if (a.bench) {
    const FrameSummary s = app->stats().summary();
    nlohmann::ordered_json j;
    j["frames"] = s.frames;
    j["period_ms"] = s.period_s * 1e3;
    j["vsync"] = app->window().hasVsync();
    j["video_driver"] = app->window().driver();
    j["dropped"] = s.dropped;
    j["dropped_fraction"] = s.frames > 1 ? double(s.dropped) / double(s.frames - 1) : 0.0;
    j["interval_ms"] = distributionJson(s.interval_ms);
    j["cpu_ms"] = distributionJson(s.cpu_ms);
    j["cpu_fraction_of_period_p50"] = s.cpu_ms.p50 / (s.period_s * 1e3);
    j["core_cpu_ms"] = distributionJson(s.core_cpu_ms);
    j["delay_shortfall_ms"] = distributionJson(distribution(app->delayShortfallsMs()));
    double load[3] = {0, 0, 0};
    if (getloadavg(load, 3) == 3) j["load_average_1min"] = load[0];
    j["physics_steps"] = app->simulation().stepIndex();
    j["physics_resyncs"] = app->scheduler().resyncs();
    std::cout << j.dump(2) << '\n';
  }
  return 0;
}

}  // namespace

void addWindowCommand(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<WindowArgs>();
  CLI::App* cmd =
      root.add_subcommand("window",
                          "Run one trial in a window in real time, driven by a device or the model "
                          "subject, with the experimenter console (F1 hides it)");
  addTrialOptions(*cmd, args->trial);
  cmd->add_option("--input", args->input,
                  "who plays: model, mouse (absolute), mouse-relative, joystick, keyboard (arrows)")
      ->capture_default_str();
  cmd->add_option("--axis", args->axis,
                  "joystick axis: leftx, lefty, rightx, righty, lefttrigger, righttrigger")
      ->capture_default_str();
  cmd->add_flag("--invert", args->invert, "invert the joystick axis");
  cmd->add_option("--dead-zone", args->dead_zone, "joystick dead zone (fraction of the range)")
      ->capture_default_str();
  cmd->add_option("--mouse-span", args->mouse_span, "mouse travel (px) from u = -1 to u = +1")
      ->capture_default_str();
  cmd->add_option("--size", args->size, "window size WxH (px)")->capture_default_str();
  cmd->add_flag("--fullscreen", args->fullscreen, "full screen on --display");
  cmd->add_option("--display", args->display, "display (monitor) index")->capture_default_str();
  cmd->add_flag("--no-console", args->no_console, "the subject's view only");
  cmd->add_option("--latency-check", args->latency_check,
                  "latency-check mode: flash the bottom-left patch while the input is above this "
                  "value");
  cmd->add_option("--target", args->target, "draw a target zone LO,HI");
  cmd->add_option("--frames", args->frames, "stop after this many frames (0 = until closed)")
      ->capture_default_str();
  cmd->add_option("--screenshot", args->screenshot, "write the last frame as PNG (with --frames)");
  cmd->add_option("--pace", args->pace,
                  "frame rate (Hz) when the display has no vsync (0: its refresh rate, else 60)")
      ->capture_default_str();
  cmd->add_flag("--bench", args->bench,
                "print frame timing (intervals, dropped frames, loop CPU per frame) as JSON");
  cmd->callback([args, &exit_code] { exit_code = runWindow(*args); });
}

}  // namespace balance::app
