#pragma once
// The window set-up of the real-time loop (lab/session_loop.h): the subject's device, SDL's
// input subsystems, the frame period, and the console's frame-timing view.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lab/realtime/frame_stats.h"
#include "ui/console_model.h"
#include "ui/input/gamepad_input.h"
#include "ui/input/input_device.h"
#include "ui/input/input_timeline.h"
#include "ui/input/mouse_input.h"
#include "ui/sdl_window.h"

namespace balance::lab {

inline constexpr double kDefaultPacingHz = 60.0;      // frame rate without vsync or a known refresh
inline constexpr double kPresentLeadSmoothing = 0.1;  // EMA weight of the newest frame's lead
inline constexpr std::size_t kRecentFrames = 240;  // frames the console's timing panel summarises
inline constexpr std::size_t kDeviceLogLines = 6;  // device events the console lists

// The subject's device for --input (joystick, keyboard, mouse, mouse-relative); null for
// the inputs that are not devices (model, script). Throws std::runtime_error otherwise.
std::unique_ptr<ui::InputDevice> makeInputDevice(const std::string& input,
                                                 const ui::GamepadConfig& gamepad,
                                                 const ui::MouseConfig& mouse);

// SDL's controller, joystick and event subsystems, with controllers heard while another
// window has the focus (the console's, a second monitor's) and a click that focuses a window
// also counting as a click. Video is started, and refused without a display, by
// ui::SdlWindow. Throws std::runtime_error; stopSdlInput() undoes it.
void startSdlInput();
void stopSdlInput();

// The frame period: the pacing asked for, else the display's refresh, else 60 Hz.
double pacedFramePeriodS(double pacing_hz, const ui::SdlWindow& window);

// The device meets its window: the mouse learns the window's width (absolute mode) or
// captures the pointer (relative mode), a controller already plugged in is opened (its
// position becomes the input from now_ns on).
void attachDevice(ui::InputDevice* device, const ui::SdlWindow& window, std::int64_t now_ns,
                  ui::InputTimeline& timeline, std::vector<ui::DeviceEvent>& device_events);

// The console's frame-timing panel from the loop's statistics (the last kRecentFrames).
// `stats` must outlive the view (it shows the recent intervals in place).
ui::TimingView timingView(const FrameStats& stats, double period_s, bool vsync, double lead_ns,
                          int resyncs);

}  // namespace balance::lab
