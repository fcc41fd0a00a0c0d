#include "ui/input/input_device.h"

#include "sim/enum_names.h"

namespace balance::ui {

std::string_view deviceEventName(DeviceEvent::Kind k) {
  static constexpr std::string_view kNames[] = {"device_lost", "device_back", "device_connected"};
  return sim::enumName(k, kNames);
}

std::string_view deviceStateName(DeviceState s) {
  static constexpr std::string_view kNames[] = {"waiting", "connected", "lost"};
  return sim::enumName(s, kNames);
}

}  // namespace balance::ui
