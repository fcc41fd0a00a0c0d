#pragma once
// The windowed half of `balancelab run`: --window (the session in the real-time loop,
// lab/session_loop.h) and --frames DIR (headless PNG frames, lab/frame_sink.h), with their
// options. cmd_run.cpp sees only this interface, so it has no UI code; main() registers the
// UI build's implementation (app/cmd_run_window.cpp) with useWindowedRun(). A build with
// BALANCE_BUILD_UI=OFF registers none: `run` is then headless only and has none of these
// options.

#include <functional>
#include <memory>
#include <string>

#include "app/window_options.h"
#include "protocols/protocol.h"
#include "protocols/script_input.h"
#include "protocols/session.h"

namespace CLI {
class App;
}

namespace balance::app {

// The window options of `run`, as text (checked by WindowedRun::check): those it shares with
// `balancelab window` and its own.
struct RunWindowArgs : WindowOptions {
  bool window = false;
  std::string console_display;  // the console in its own window on this display (empty: none)
  std::string console_size = "1280x720";
  bool unattended = false;
  std::string max_frames = "0";
  std::string screenshot;
  // Headless: PNG frames of every trial while the session runs (lab/frame_sink.h).
  std::string frames_dir;
  std::string frames_fps = "60";
  std::string frames_size = "1280x720";
};

// A session opened in its window, not run yet.
class OpenWindow {
 public:
  virtual ~OpenWindow() = default;
  virtual const protocols::Session& session() const = 0;
  // Frames until the window is closed, --max-frames are done, or (--unattended) the session
  // has ended; stop_requested (SIGINT) aborts the session.
  virtual void run(const std::function<bool()>& stop_requested) = 0;
};

// What `run` hands the window: the prepared session and the command line's choices.
struct WindowedSession {
  const protocols::Protocol& protocol;
  protocols::SessionInfo info;
  protocols::TrialSink& sink;
  protocols::SessionOptions options;
  const protocols::InputScript* script = nullptr;
  std::string input;  // model, script:FILE, joystick, mouse, mouse-relative, keyboard
};

class WindowedRun {
 public:
  virtual ~WindowedRun() = default;
  // --window and its options on `run`.
  virtual void addOptions(CLI::App& cmd, RunWindowArgs& w) const = 0;
  // Checks the window options and the input (model, script:FILE, joystick, mouse,
  // mouse-relative, keyboard). Throws UsageError.
  virtual void check(const RunWindowArgs& w, const std::string& input) const = 0;
  // --frames DIR (headless): the sink that draws the frames of session()'s trials in front
  // of `inner`, or null without --frames. Throws UsageError (DIR cannot be created).
  virtual std::unique_ptr<protocols::TrialSink> frameSink(
      const RunWindowArgs& w, protocols::TrialSink& inner,
      std::function<const protocols::Session*()> session) const = 0;
  // Opens the window and makes the session. Throws std::runtime_error when there is no
  // display, protocols::SessionError when the session cannot start.
  virtual std::unique_ptr<OpenWindow> open(WindowedSession s, const RunWindowArgs& w) const = 0;
};

// The windowed half in use (null: none registered, `run` is headless only).
const WindowedRun* windowedRun();
void useWindowedRun(const WindowedRun* w);
// The UI build's implementation (defined in app/cmd_run_window.cpp, BALANCE_BUILD_UI only).
const WindowedRun& uiWindowedRun();

}  // namespace balance::app
