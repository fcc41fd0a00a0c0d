#include "figures/layers.h"

namespace balance::figures {

Grid Grid::centredOn(int nx, int ny, double x0, double x1, double y0, double y1) {
  const double hx = nx > 1 ? 0.5 * (x1 - x0) / (nx - 1) : 0.5;
  const double hy = ny > 1 ? 0.5 * (y1 - y0) / (ny - 1) : 0.5;
  return {nx, ny, x0 - hx, x1 + hx, y0 - hy, y1 + hy};
}

}  // namespace balance::figures
