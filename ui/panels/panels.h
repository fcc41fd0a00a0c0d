#pragma once
// The console's panels, one per file (as Tracy's TracyView_*.cpp). Each draws one ImGui
// window from the model and records its controls' rectangles.

#include <map>
#include <string>

#include "ui/console_model.h"

namespace balance::ui {

using ControlRects = std::map<std::string, ControlRect, std::less<>>;

// Pause / resume / restart, sim time, trial status (ui/panels/trial_control_panel.cpp).
void drawTrialControlPanel(const TrialView& t, ConsoleActions& actions, ControlRects& rects);
// Device kind, name, state, live input and its event log (ui/panels/device_panel.cpp).
void drawDevicePanel(const DeviceView& d);
// Frame intervals, dropped frames, loop CPU time (ui/panels/frame_timing_panel.cpp).
void drawFrameTimingPanel(const TimingView& t);
// Live plots of the displayed state, the input and the mv (ui/panels/live_plot_panel.cpp).
void drawLivePlotPanel(const LiveSeries& s);

}  // namespace balance::ui
