#pragma once
// Connected regions of equal class on a grid (4-neighbourhood), and where to label each:
// the member cell nearest the region's centroid (regions such as a stability chart's may be
// non-convex, so the centroid itself can lie outside).

#include <vector>

#include "figures/layers.h"

namespace balance::figures {

struct RegionSpot {
  int value = 0;         // the region's class
  int i = 0, j = 0;      // the cell to label
  std::size_t size = 0;  // cells in the region
};

// One spot per connected region with at least `min_cells` cells, in scan order (j outer).
std::vector<RegionSpot> regionSpots(const Grid& g, const std::vector<int>& values,
                                    std::size_t min_cells);

}  // namespace balance::figures
