// The windowed half of `balancelab run` (app/windowed_run.h): --window and --frames, their
// options and checks, and the session opened in the real-time loop (lab/session_loop.h).
// Built with BALANCE_BUILD_UI only; main() registers it.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <filesystem>
#include <string_view>

#include "app/cli_util.h"
#include "app/size_option.h"
#include "app/window_options.h"
#include "app/windowed_run.h"
#include "lab/frame_sink.h"
#include "lab/session_loop.h"

namespace balance::app {

namespace {

void addRunWindowOptions(CLI::App& cmd, RunWindowArgs& w) {
  cmd.add_flag("--window", w.window,
               "run the session in a window in real time, with the subject view and the "
               "experimenter console (F1 hides it); --input may then also be joystick, mouse, "
               "mouse-relative or keyboard");
  addWindowOptions(cmd, w, "window: ");
  cmd.add_option("--console-display", w.console_display,
                 "window: the experimenter console in a window of its own on this display "
                 "(a second monitor), not over the subject's scene");
  cmd.add_option("--console-size", w.console_size, "window: the console window's size WxH (px)")
      ->capture_default_str();
  cmd.add_flag("--unattended", w.unattended,
               "window: instructions and trials start without the experimenter's Start, and the "
               "window closes when the session ends (demos, tests)");
  cmd.add_option("--max-frames", w.max_frames,
                 "window: close after this many frames (0 = until closed)")
      ->capture_default_str();
  cmd.add_option("--screenshot", w.screenshot, "window: write the last frame as PNG");
  cmd.add_option("--frames", w.frames_dir,
                 "headless: write PNG frames of every trial as the subject would have seen them "
                 "into DIR/trial_NNNN/ (as `balancelab render --db`)");
  cmd.add_option("--frames-fps", w.frames_fps, "with --frames: frames per second of sim time")
      ->capture_default_str();
  cmd.add_option("--frames-size", w.frames_size, "with --frames: frame size WxH (px)")
      ->capture_default_str();
}

// The loop's options for the session's window. Throws UsageError.
lab::SessionLoopOptions loopOptions(const RunWindowArgs& w, const std::string& input) {
  const std::array<std::string_view, 5> devices{"model", "mouse", "mouse-relative", "joystick",
                                                "keyboard"};
  if (std::find(devices.begin(), devices.end(), input) == devices.end() &&
      input.rfind("script:", 0) != 0) {
    throw UsageError("--input", "'" + input +
                                    "' is not one of model, script:FILE, joystick, mouse, "
                                    "mouse-relative, keyboard");
  }
  lab::SessionLoopOptions o;
  applyWindowOptions(w, input, o);
  if (!w.console_display.empty()) {
    if (w.no_console) {
      throw UsageError("--console-display",
                       "asks for the console; --no-console for none: give one");
    }
    o.console_window = true;
    o.console_config.display = static_cast<int>(parseCount(w.console_display, "--console-display"));
    const PixelSize cs = parsePixelSize(w.console_size, "--console-size");
    o.console_config.width = cs.width;
    o.console_config.height = cs.height;
  }
  parseCount(w.max_frames, "--max-frames");
  o.auto_start = w.unattended;
  o.close_at_end = w.unattended;
  return o;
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
  (void)loopOptions(w, input);
}

class LoopWindow final : public OpenWindow {
 public:
  LoopWindow(WindowedSession s, const RunWindowArgs& w)
      : loop_(s.protocol, s.info, s.sink, std::move(s.options), [&] {
          lab::SessionLoopOptions o = loopOptions(w, s.input);
          o.window.title = "balancelab: " + s.protocol.study.name + ", subject " + s.info.subject;
          o.script = s.script;
          return o;
        }()) {
    run_.max_frames = static_cast<long long>(parseCount(w.max_frames, "--max-frames"));
    run_.screenshot = w.screenshot;
  }
  const protocols::Session& session() const override { return loop_.session(); }
  void run(const std::function<bool()>& stop_requested) override {
    run_.stop_requested = stop_requested;
    lab::runFrames(loop_, run_);
  }

 private:
  lab::SessionLoop loop_;
  lab::FrameRun run_;
};

class UiWindowedRun final : public WindowedRun {
 public:
  void addOptions(CLI::App& cmd, RunWindowArgs& w) const override { addRunWindowOptions(cmd, w); }
  void check(const RunWindowArgs& w, const std::string& input) const override {
    checkRunWindowArgs(w, input);
  }
  std::unique_ptr<protocols::TrialSink> frameSink(
      const RunWindowArgs& w, protocols::TrialSink& inner,
      std::function<const protocols::Session*()> session) const override {
    if (w.frames_dir.empty()) return nullptr;
    std::error_code ec;
    std::filesystem::create_directories(w.frames_dir, ec);
    if (ec || !std::filesystem::is_directory(w.frames_dir)) {
      throw UsageError("--frames", "cannot create the directory '" + w.frames_dir + "'");
    }
    lab::FrameRendererOptions o;
    o.fps = parseNumber(w.frames_fps, "--frames-fps");
    const PixelSize size = parsePixelSize(w.frames_size, "--frames-size");
    o.width = size.width;
    o.height = size.height;
    return std::make_unique<lab::FrameSink>(inner, w.frames_dir, o, std::move(session));
  }
  std::unique_ptr<OpenWindow> open(WindowedSession s, const RunWindowArgs& w) const override {
    return std::make_unique<LoopWindow>(std::move(s), w);
  }
};

}  // namespace

const WindowedRun& uiWindowedRun() {
  static const UiWindowedRun ui{};
  return ui;
}

}  // namespace balance::app
