#include "lab/window_setup.h"

#include <algorithm>
#include <stdexcept>

#include "ui/input/keyboard_input.h"

namespace balance::lab {

namespace {
constexpr Uint32 kSdlInputSystems = SDL_INIT_GAMECONTROLLER | SDL_INIT_JOYSTICK | SDL_INIT_EVENTS;
}  // namespace

std::unique_ptr<ui::InputDevice> makeInputDevice(const std::string& input,
                                                 const ui::GamepadConfig& gamepad,
                                                 const ui::MouseConfig& mouse) {
  if (input == "model" || input == "script") return nullptr;
  if (input == "joystick") return std::make_unique<ui::GamepadInput>(gamepad);
  if (input == "keyboard") return std::make_unique<ui::KeyboardInput>();
  if (input == "mouse" || input == "mouse-relative") {
    ui::MouseConfig m = mouse;
    m.mode = input == "mouse" ? ui::MouseConfig::Mode::Absolute : ui::MouseConfig::Mode::Relative;
    return std::make_unique<ui::MouseInput>(m);
  }
  throw std::runtime_error(
      "unknown input '" + input +
      "' (accepted: model, script, mouse, mouse-relative, joystick, keyboard)");
}

void startSdlInput() {
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
  SDL_SetHint(SDL_HINT_MOUSE_FOCUS_CLICKTHROUGH, "1");
  if (SDL_InitSubSystem(kSdlInputSystems) != 0) {
    throw std::runtime_error(std::string("SDL could not start: ") + SDL_GetError());
  }
}

void stopSdlInput() {
  SDL_QuitSubSystem(kSdlInputSystems);
}

double pacedFramePeriodS(double pacing_hz, const ui::SdlWindow& window) {
  const double hz = pacing_hz > 0            ? pacing_hz
                    : window.refreshHz() > 0 ? window.refreshHz()
                                             : kDefaultPacingHz;
  return 1.0 / hz;
}

void attachDevice(ui::InputDevice* device, const ui::SdlWindow& window, std::int64_t now_ns,
                  ui::InputTimeline& timeline, std::vector<ui::DeviceEvent>& device_events) {
  if (auto* mouse = dynamic_cast<ui::MouseInput*>(device)) {
    mouse->setWindowWidth(window.width());
    if (mouse->config().mode == ui::MouseConfig::Mode::Relative) SDL_SetRelativeMouseMode(SDL_TRUE);
  }
  if (auto* pad = dynamic_cast<ui::GamepadInput*>(device)) {
    pad->openExisting(now_ns, timeline, device_events);
  }
}

ui::TimingView timingView(const FrameStats& stats, double period_s, bool vsync, double lead_ns,
                          int resyncs) {
  ui::TimingView t;
  t.frames = stats.frames();
  t.dropped = stats.dropped();
  t.period_ms = period_s * 1e3;
  t.vsync = vsync;
  t.last_interval_ms = stats.lastIntervalS() * 1e3;
  const auto& cpu = stats.cpuMs();
  const std::size_t nc = std::min(cpu.size(), kRecentFrames);
  if (nc > 0) {
    const Distribution d = distribution({cpu.end() - static_cast<std::ptrdiff_t>(nc), cpu.end()});
    t.cpu_p50_ms = d.p50;
    t.cpu_p99_ms = d.p99;
  }
  t.lead_ms = lead_ns * 1e-6;
  t.resyncs = resyncs;
  const auto& iv = stats.intervalsMs();
  const std::size_t ni = std::min(iv.size(), kRecentFrames);
  t.recent_intervals_ms = std::span<const float>(iv.data() + (iv.size() - ni), ni);
  return t;
}

}  // namespace balance::lab
