#include "figures/grid_regions.h"

#include <cmath>
#include <utility>

namespace balance::figures {

std::vector<RegionSpot> regionSpots(const Grid& g, const std::vector<int>& values,
                                    std::size_t min_cells) {
  const int nx = g.nx, ny = g.ny;
  auto at = [&](int i, int j) { return values[static_cast<std::size_t>(j) * nx + i]; };
  std::vector<char> seen(g.cells(), 0);
  std::vector<RegionSpot> spots;
  std::vector<std::pair<int, int>> stack, cells;
  for (int j0 = 0; j0 < ny; ++j0) {
    for (int i0 = 0; i0 < nx; ++i0) {
      if (seen[static_cast<std::size_t>(j0) * nx + i0]) continue;
      const int v = at(i0, j0);
      stack.assign(1, {i0, j0});
      cells.clear();
      seen[static_cast<std::size_t>(j0) * nx + i0] = 1;
      while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        cells.push_back({i, j});
        const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int a = i + di[k], b = j + dj[k];
          if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
          const std::size_t idx = static_cast<std::size_t>(b) * nx + a;
          if (seen[idx] || at(a, b) != v) continue;
          seen[idx] = 1;
          stack.push_back({a, b});
        }
      }
      if (cells.size() < min_cells) continue;
      double cx = 0.0, cy = 0.0;
      for (const auto& [i, j] : cells) {
        cx += i;
        cy += j;
      }
      cx /= static_cast<double>(cells.size());
      cy /= static_cast<double>(cells.size());
      auto best = cells.front();
      for (const auto& p : cells) {
        if (std::hypot(p.first - cx, p.second - cy) < std::hypot(best.first - cx, best.second - cy))
          best = p;
      }
      spots.push_back({v, best.first, best.second, cells.size()});
    }
  }
  return spots;
}

}  // namespace balance::figures
