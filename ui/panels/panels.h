#pragma once
// The console's panels, one per file (as Tracy's TracyView_*.cpp). Each draws one ImGui
// window from the model and records its controls' rectangles.

#include <map>
#include <span>
#include <string>

#include "ui/console_model.h"
#include "ui/setup_model.h"

namespace balance::ui {

using ControlRects = std::map<std::string, ControlRect, std::less<>>;

// Pause / resume / restart, sim time, trial status (ui/panels/trial_control_panel.cpp).
void drawTrialControlPanel(const TrialView& t, ConsoleActions& actions, ControlRects& rects);
// A protocol session: protocol, subject, phase, start / pause / abort trial / abort session,
// the trial list with outcomes, notes (ui/panels/session_panel.cpp). `note` is the text
// field's buffer (kept by the console between frames).
inline constexpr float kSessionPanelWidth = 380.0f;   // px
inline constexpr float kSessionPanelHeight = 330.0f;  // px
void drawSessionPanel(const SessionView& s, ConsoleActions& actions, ControlRects& rects,
                      std::span<char> note);
// Device kind, name, state, live input and its event log (ui/panels/device_panel.cpp).
// `top`: the panel's first position (px from the window's top), below the left column's
// first panel.
void drawDevicePanel(const DeviceView& d, float top = 170);
// Frame intervals, dropped frames, loop CPU time (ui/panels/frame_timing_panel.cpp).
void drawFrameTimingPanel(const TimingView& t, float top = 330);
// Live plots of the displayed state, the input and the mv (ui/panels/live_plot_panel.cpp).
void drawLivePlotPanel(const LiveSeries& s);
// The stability chart of the current condition with the subject's identified points and
// their 95 % regions (ui/panels/stability_chart_panel.cpp).
void drawStabilityChartPanel(const StabilityChartView& v);
// The set-up screen (balancelab with no subcommand): protocol, subject, fields, seed,
// database, device, Start and Quit, filling the window (ui/panels/setup_panel.cpp).
void drawSetupPanel(const SetupView& v, SetupFields& f, SetupActions& actions, ControlRects& rects);

}  // namespace balance::ui
