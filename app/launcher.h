#pragma once
// `balancelab` with no subcommand: the set-up screen in a window (ui/setup_screen.h over
// app/launcher_state.h). Start closes it and runs the session exactly as `balancelab run
// PROTOCOL --subject S --db DB --window` (app/run_session.h); when the session's window is
// closed the set-up screen comes back for the next subject. Built with BALANCE_BUILD_UI only.

#include <functional>
#include <memory>
#include <stdexcept>

#include "app/launcher_state.h"
#include "ui/sdl_window.h"
#include "ui/setup_screen.h"

namespace CLI {
class App;
}

namespace balance::app {

class LauncherWindow {
 public:
  enum class Result { None, Start, Quit };

  // Opens the window. Throws std::runtime_error when there is no display.
  LauncherWindow(LauncherState& state, const ui::WindowConfig& config);
  ~LauncherWindow();
  LauncherWindow(const LauncherWindow&) = delete;
  LauncherWindow& operator=(const LauncherWindow&) = delete;

  // One frame: events (closing the window is Quit), the panel, its actions on the state.
  Result frame();

  ui::SdlWindow& window() { return *window_; }
  ui::SetupScreen& screen() { return *screen_; }

 private:
  LauncherState& state_;
  std::unique_ptr<ui::SdlWindow> window_;
  std::unique_ptr<ui::SetupScreen> screen_;
};

// The set-up screen's window (title, size).
ui::WindowConfig launcherWindowConfig();

// The set-up screen's first window could not open (no display, no GL 3.3): SDL's reason.
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The loop: set-up screen, session, set-up screen, ... until Quit. Returns the exit code
// (0; 130 when a session was interrupted). Throws NoDisplayError when the set-up screen's
// first window cannot open.
int runLauncher(const LauncherOptions& o);

// `balancelab` with no subcommand (app/main.cpp): adds the root's hidden test option
// (--launcher-max-frames N) and returns what runs the set-up screen: without a display
// (no DISPLAY / WAYLAND_DISPLAY, or SDL cannot open video) one line on stderr and exit 2.
std::function<int()> addLauncher(CLI::App& root);

}  // namespace balance::app
