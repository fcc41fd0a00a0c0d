#include "ui/view.h"

#include <algorithm>

namespace balance::ui {

View fitView(const WorldBox& box, int width_px, int height_px, double margin) {
  View v;
  v.width_px = width_px;
  v.height_px = height_px;
  v.centre = {0.5 * (box.x_min + box.x_max), 0.5 * (box.y_min + box.y_max)};
  const double w = std::max(box.x_max - box.x_min, 1e-9);
  const double h = std::max(box.y_max - box.y_min, 1e-9);
  const double usable = 1.0 - 2.0 * margin;
  v.px_per_m = std::min(usable * width_px / w, usable * height_px / h);
  return v;
}

}  // namespace balance::ui
