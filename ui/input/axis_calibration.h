#pragma once
// A joystick axis's raw reading (SDL: -32768..32767) to the normalized input u in [-1, 1]:
// centre and range calibration, dead zone, inversion.
//
//   d = raw - centre;  v = d / (d < 0 ? negative_range : positive_range), clamped to [-1, 1];
//   |v| <= dead_zone -> 0, else sign(v) (|v| - dead_zone) / (1 - dead_zone)  (continuous);
//   u = invert ? -v : v.
// The dead zone here is the device's (sensor noise at rest); the protocol's own dead zone on
// u is applied later, in the input mapping (sim/input_path.h).

#include <cstdint>

namespace balance::ui {

struct AxisCalibration {
  double centre = 0.0;              // raw units, the reading at rest
  double negative_range = 32768.0;  // raw units from centre to full deflection below it
  double positive_range = 32767.0;  // raw units from centre to full deflection above it
  double dead_zone = 0.0;           // 1, fraction of the range read as 0
  bool invert = false;

  double normalize(double raw) const;
};

// Learns a calibration: hold the stick at rest (rest samples), then move it to both ends
// (range samples).
class AxisCalibrator {
 public:
  void addRest(double raw);
  void addRange(double raw);
  // The calibration learnt so far; fields without samples keep `base`'s values. Throws
  // std::runtime_error if the range samples do not reach both sides of the centre.
  AxisCalibration result(const AxisCalibration& base = {}) const;

 private:
  double rest_sum_ = 0;
  long rest_n_ = 0;
  double min_ = 1e300, max_ = -1e300;
  long range_n_ = 0;
};

}  // namespace balance::ui
