#include "app/launcher.h"

#include <SDL.h>
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "app/cli_util.h"
#include "data/database_error.h"

namespace balance::app {

namespace {

constexpr Uint32 kIdleFrameMs = 16;  // without vsync (Xvfb): ~60 frames/s, not a busy loop

}  // namespace

ui::WindowConfig launcherWindowConfig() {
  ui::WindowConfig c;
  c.title = "balancelab: set up a session";
  c.width = 960;
  c.height = 720;
  return c;
}

LauncherWindow::LauncherWindow(LauncherState& state, const ui::WindowConfig& config)
    : state_(state) {
  SDL_SetHint(SDL_HINT_MOUSE_FOCUS_CLICKTHROUGH, "1");
  window_ = std::make_unique<ui::SdlWindow>(config);
  window_->makeCurrent();
  screen_ = std::make_unique<ui::SetupScreen>(*window_);
}

LauncherWindow::~LauncherWindow() {
  screen_.reset();  // its GL objects go while the window's context exists
  window_.reset();
}

LauncherWindow::Result LauncherWindow::frame() {
  Result result = Result::None;
  SDL_Event e;
  while (SDL_PollEvent(&e) != 0) {
    if (e.type == SDL_QUIT ||
        (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE)) {
      result = Result::Quit;
    }
    screen_->handleEvent(e);
  }
  window_->makeCurrent();
  const ui::SetupActions a = screen_->draw(state_.view(), state_.fields());
  window_->present();
  if (!window_->hasVsync()) SDL_Delay(kIdleFrameMs);
  if (a.pick >= 0) {
    state_.pick(a.pick);
  } else if (a.load) {
    state_.load();
  } else if (a.edited) {
    state_.check();
  }
  if (a.quit) result = Result::Quit;
  if (result == Result::None && a.start && state_.choice()) result = Result::Start;
  return result;
}

int runLauncher(const LauncherOptions& o) {
  LauncherState state(o);
  for (bool first = true;; first = false) {
    std::optional<RunArgs> run;
    {
      std::unique_ptr<LauncherWindow> w;
      try {
        w = std::make_unique<LauncherWindow>(state, launcherWindowConfig());
      } catch (const std::runtime_error& e) {
        if (!first) throw;  // it opened before: not a missing display
        throw NoDisplayError(e.what());
      }
      for (long long n = 0; !run; ++n) {
        if (o.max_frames > 0 && n >= o.max_frames) return 0;
        const LauncherWindow::Result r = w->frame();
        if (r == LauncherWindow::Result::Quit) return 0;
        if (r == LauncherWindow::Result::Start) run = state.choice();
      }
    }  // the set-up screen's window closes; the session opens its own
    std::string summary = "subject " + run->subject + ": ";
    try {
      RunOutcome out;
      const int code = runSession(*run, &out);
      if (code == 130) return code;  // Ctrl-C: the experimenter ends the program
      summary += "session " + std::to_string(out.session_id) + " " + out.status + ", " +
                 std::to_string(out.trials) + " trials, seed " + std::to_string(out.seed) + " -> " +
                 run->db;
      if (code != 0) summary += " (exit code " + std::to_string(code) + ": see the terminal)";
    } catch (const UsageError& e) {
      summary += std::string("not started: ") + e.what();
    } catch (const data::DatabaseError& e) {
      summary += std::string("not started, database: ") + e.what();
    }
    std::cerr << "balancelab: " << summary << '\n';
    state.sessionEnded(summary);
  }
}

std::function<int()> addLauncher(CLI::App& root) {
  auto options = std::make_shared<LauncherOptions>();
  root.add_option("--launcher-max-frames", options->max_frames,
                  "tests: close the set-up screen after N frames")
      ->group("");  // hidden
  return [options]() -> int {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    const bool display =
        (x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0');
    const char* kHeadless =
        "; the headless subcommands (run, check, export, render, analyze, ...) need none: see "
        "`balancelab --help`";
    if (!display) {
      std::cerr << "balancelab: the experimenter's console needs a display (DISPLAY and "
                   "WAYLAND_DISPLAY are unset)"
                << kHeadless << '\n';
      return kExitUsage;
    }
    try {
      return runLauncher(*options);
    } catch (const NoDisplayError& e) {
      std::cerr << "balancelab: the experimenter's console needs a display (" << e.what() << ")"
                << kHeadless << '\n';
      return kExitUsage;
    } catch (const std::exception& e) {
      std::cerr << "balancelab: " << e.what() << '\n';
      return 1;
    }
  };
}

}  // namespace balance::app
