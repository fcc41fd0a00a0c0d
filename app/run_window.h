#pragma once
// `balancelab run PROTOCOL --window`: the session in the window (app/session_window.h),
// with the real devices or the model subject / a script. Built with BALANCE_BUILD_UI only;
// cmd_run.cpp calls these when BALANCE_HAVE_UI is defined.

#include <functional>
#include <memory>
#include <string>

#include "protocols/protocol.h"
#include "protocols/script_input.h"
#include "protocols/session.h"

namespace CLI {
class App;
}

namespace balance::app {

class SessionWindow;

struct RunWindowArgs {
  bool window = false;
  std::string axis = "leftx";
  bool invert = false;
  std::string dead_zone = "0";
  std::string mouse_span = "800";
  std::string size = "1280x720";
  bool fullscreen = false;
  std::string display = "0";
  bool no_console = false;
  std::string console_display;  // the console in its own window on this display (empty: none)
  std::string console_size = "1280x720";
  std::string pace = "0";
  bool unattended = false;
  std::string max_frames = "0";
  std::string screenshot;
  std::string latency_check;  // threshold u: the latency-check patch (empty: off)
  // Headless: PNG frames of every trial while the session runs (app/frame_sink.h).
  std::string frames_dir;
  std::string frames_fps = "60";
  std::string frames_size = "1280x720";
};

// The window options of `run` (all but --window need it).
void addRunWindowOptions(CLI::App& cmd, RunWindowArgs& w);
// Checks the window options and the input (model, script:FILE, joystick, mouse,
// mouse-relative, keyboard). Throws UsageError.
void checkRunWindowArgs(const RunWindowArgs& w, const std::string& input);

// --frames DIR (headless): the sink that draws the frames in front of `inner`, or null.
std::unique_ptr<protocols::TrialSink> makeFrameSink(const RunWindowArgs& w,
                                                    protocols::TrialSink& inner);
void setFrameSinkSession(protocols::TrialSink& frame_sink, const protocols::Session* s);

// Opens the window and makes the session (not run yet). Throws std::runtime_error when there
// is no display, protocols::SessionError when the session cannot start.
std::unique_ptr<SessionWindow> openRunWindow(const protocols::Protocol& protocol,
                                             protocols::SessionInfo info,
                                             protocols::TrialSink& sink,
                                             protocols::SessionOptions options,
                                             const protocols::InputScript* script,
                                             const std::string& input, const RunWindowArgs& w);
// Runs frames until the window is closed, --max-frames are done, or (--unattended) the
// session has ended; stop_requested (SIGINT) aborts the session.
void runWindowLoop(SessionWindow& win, const RunWindowArgs& w,
                   const std::function<bool()>& stop_requested);
const protocols::Session& windowSession(const SessionWindow& win);

}  // namespace balance::app
