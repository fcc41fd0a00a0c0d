#include "figures/color.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace balance::figures {

ColorScale ColorScale::viridis() {
  return ColorScale({Color::rgb8(68, 1, 84), Color::rgb8(59, 82, 139), Color::rgb8(33, 145, 140),
                     Color::rgb8(94, 201, 98), Color::rgb8(253, 231, 37)});
}

ColorScale::ColorScale(std::vector<Color> stops) : stops_(std::move(stops)) {
  if (stops_.size() < 2) throw std::invalid_argument("a colour scale needs at least two stops");
}

Color ColorScale::at(double t) const {
  t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  const double s = t * static_cast<double>(stops_.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(s), stops_.size() - 2);
  const double u = s - static_cast<double>(k);
  const Color& a = stops_[k];
  const Color& b = stops_[k + 1];
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b),
          a.a + u * (b.a - a.a)};
}

}  // namespace balance::figures
