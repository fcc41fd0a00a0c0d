// balancelab window: one trial in a window, in real time: a one-condition protocol
// (lab/one_trial_protocol.h) run by the one real-time loop (lab/session_loop.h), so the trial
// ends by the protocol's criteria as a headless session's does.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/session_provenance.h"
#include "app/subcommand.h"
#include "app/trial_options.h"
#include "app/window_options.h"
#include "data/database.h"
#include "lab/one_trial_protocol.h"
#include "lab/session_loop.h"
#include "sim/spec_error.h"

namespace balance::app {

namespace {

struct WindowArgs : WindowOptions {
  TrialOptions trial;
  std::string input = "model";
  std::string target;
  std::string frames = "0";
  std::string screenshot;
  bool bench = false;
};

nlohmann::ordered_json distributionJson(const lab::Distribution& d) {
  return {{"mean", d.mean}, {"p50", d.p50}, {"p95", d.p95},
          {"p99", d.p99},   {"max", d.max}, {"min", d.min}};
}

// The loop's options from the command line. Throws UsageError.
lab::SessionLoopOptions loopOptions(const WindowArgs& a) {
  const std::array<std::string_view, 5> inputs{"model", "mouse", "mouse-relative", "joystick",
                                               "keyboard"};
  if (std::find(inputs.begin(), inputs.end(), a.input) == inputs.end()) {
    throw UsageError("--input", "'" + a.input +
                                    "' is not one of model, mouse, mouse-relative, "
                                    "joystick, keyboard");
  }
  lab::SessionLoopOptions o;
  applyWindowOptions(a, a.input, o);
  o.one_trial_console = true;
  o.auto_start = true;  // the trial starts with the window; the window stays until closed
  if (!a.target.empty()) {
    const std::size_t c = a.target.find(',');
    if (c == std::string::npos) throw UsageError("--target", "give LO,HI (e.g. -0.1,0.1)");
    o.target = ui::TargetZone{parseNumber(a.target.substr(0, c), "--target"),
                              parseNumber(a.target.substr(c + 1), "--target")};
  }
  return o;
}

void printBench(const lab::SessionLoop& loop, const ui::SdlWindow& window) {
  const lab::FrameSummary s = loop.stats().summary();
  nlohmann::ordered_json j;
  j["frames"] = s.frames;
  j["period_ms"] = s.period_s * 1e3;
  j["vsync"] = window.hasVsync();
  j["video_driver"] = window.driver();
  j["dropped"] = s.dropped;
  j["dropped_fraction"] = s.frames > 1 ? double(s.dropped) / double(s.frames - 1) : 0.0;
  j["interval_ms"] = distributionJson(s.interval_ms);
  j["cpu_ms"] = distributionJson(s.cpu_ms);
  j["cpu_fraction_of_period_p50"] = s.cpu_ms.p50 / (s.period_s * 1e3);
  j["core_cpu_ms"] = distributionJson(s.core_cpu_ms);
  j["delay_shortfall_ms"] = distributionJson(lab::distribution(loop.delayShortfallsMs()));
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) j["load_average_1min"] = load[0];
  j["physics_steps"] = loop.stepsRun();
  j["physics_resyncs"] = loop.resyncs();
  std::cout << j.dump(2) << '\n';
}

int runWindow(const WindowArgs& a) {
  const sim::TrialConfig trial = buildTrialConfig(a.trial);
  const lab::SessionLoopOptions o = loopOptions(a);
  const long long frames = static_cast<long long>(parseCount(a.frames, "--frames"));
  const protocols::Protocol protocol = lab::oneTrialProtocol(trial, "balancelab window");
  protocols::SessionInfo info = cliSessionInfo();
  info.subject = "-";
  info.seed = trial.seed;
  info.input_source = a.input;
  info.input_device_name = a.input == "model" ? "model subject (delayed PD)" : a.input;
  info.protocol_text = commandLine();  // no protocol file: the command line says the trial
  info.started_utc = data::utcNow();
  protocols::SessionOptions so;
  so.utc_now = [] { return data::utcNow(); };

  lab::DiscardSink sink;  // `window` writes no database (`run --window` does)
  std::unique_ptr<lab::SessionLoop> loop;
  try {
    loop = std::make_unique<lab::SessionLoop>(protocol, info, sink, so, o);
  } catch (const protocols::SessionError& e) {
    throw UsageError("--input", e.what());
  } catch (const sim::SpecError&) {
    throw;
  } catch (const std::exception& e) {
    // No display (or no GL 3.3): the environment, not a failure of the program.
    std::cerr << "balancelab window: " << e.what() << '\n';
    return kExitUsage;
  }
  lab::FrameRun run;
  run.max_frames = frames;
  run.screenshot = a.screenshot;
  lab::runFrames(*loop, run);
  if (a.bench) printBench(*loop, loop->window());
  return 0;
}

}  // namespace

void addWindowCommand(CLI::App& root, int& exit_code) {
  auto [cmd, args] =
      addSubcommand(root, exit_code, runWindow, "window",
                    "Run one trial in a window in real time, driven by a device or the model "
                    "subject, with the experimenter console (F1 hides it)");
  addTrialOptions(*cmd, args->trial);
  cmd->add_option("--input", args->input,
                  "who plays: model, mouse (absolute), mouse-relative, joystick, keyboard (arrows)")
      ->capture_default_str();
  addWindowOptions(*cmd, *args, "");
  cmd->add_option("--target", args->target, "draw a target zone LO,HI");
  cmd->add_option("--frames", args->frames, "stop after this many frames (0 = until closed)")
      ->capture_default_str();
  cmd->add_option("--screenshot", args->screenshot, "write the last frame as PNG");
  cmd->add_flag("--bench", args->bench,
                "print frame timing (intervals, dropped frames, loop CPU per frame) as JSON");
}

}  // namespace balance::app
