#include "ui/input/axis_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace balance::ui {

double AxisCalibration::normalize(double raw) const {
  const double d = raw - centre;
  const double range = d < 0 ? negative_range : positive_range;
  double v = range > 0 ? std::clamp(d / range, -1.0, 1.0) : 0.0;
  const double a = std::abs(v);
  if (a <= dead_zone) {
    v = 0.0;
  } else if (dead_zone > 0) {
    v = std::copysign((a - dead_zone) / (1.0 - dead_zone), v);
  }
  return invert ? -v : v;
}

void AxisCalibrator::addRest(double raw) {
  rest_sum_ += raw;
  ++rest_n_;
}

void AxisCalibrator::addRange(double raw) {
  min_ = std::min(min_, raw);
  max_ = std::max(max_, raw);
  ++range_n_;
}

AxisCalibration AxisCalibrator::result(const AxisCalibration& base) const {
  AxisCalibration c = base;
  if (rest_n_ > 0) c.centre = rest_sum_ / static_cast<double>(rest_n_);
  if (range_n_ > 0) {
    if (!(min_ < c.centre && max_ > c.centre)) {
      throw std::runtime_error("calibration: move the stick to both ends of the axis");
    }
    c.negative_range = c.centre - min_;
    c.positive_range = max_ - c.centre;
  }
  return c;
}

}  // namespace balance::ui
