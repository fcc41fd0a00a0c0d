#include "ui/input/input_device.h"

namespace balance::ui {

std::string_view deviceEventName(DeviceEvent::Kind k) {
  switch (k) {
    case DeviceEvent::Kind::Lost:
      return "device_lost";
    case DeviceEvent::Kind::Back:
      return "device_back";
    case DeviceEvent::Kind::Connected:
      return "device_connected";
  }
  return "device";
}

std::string_view deviceStateName(DeviceState s) {
  switch (s) {
    case DeviceState::Waiting:
      return "waiting";
    case DeviceState::Connected:
      return "connected";
    case DeviceState::Lost:
      return "lost";
  }
  return "?";
}

}  // namespace balance::ui
