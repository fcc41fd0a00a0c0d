#pragma once
// What a figure draws inside its axes, in data coordinates: lines, scatter markers, heat maps
// (a value per grid cell through a colour scale) and regions (an integer class per grid cell,
// each class one colour, large regions labelled with their class). Layers are drawn in the
// order they are added, clipped to the axes.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "figures/color.h"

namespace balance::figures {

struct Point {
  double x = 0.0, y = 0.0;  // data units; a NaN coordinate breaks a line
};

// A regular grid of nx x ny cells over [x_lo, x_hi] x [y_lo, y_hi]: cell (i, j) covers
// [x_lo + i dx, x_lo + (i + 1) dx] x [y_lo + j dy, y_lo + (j + 1) dy]; per-cell values are
// row-major with y outer and j = 0 the lowest row (as sim::ChartResult and SweepResult).
struct Grid {
  int nx = 0, ny = 0;
  double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;

  // Cells centred on nx x ny points from (x0, y0) to (x1, y1), each half a step wide around
  // its point (a single point gets a cell of width 1).
  static Grid centredOn(int nx, int ny, double x0, double x1, double y0, double y1);
  double dx() const { return (x_hi - x_lo) / nx; }
  double dy() const { return (y_hi - y_lo) / ny; }
  std::size_t cells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
};

struct LegendEntry {
  enum class Mark { Swatch, Line, Marker, Gradient };
  Mark mark = Mark::Swatch;
  Color color;
  std::string text;
  std::optional<ColorScale> scale;  // Gradient only
};

struct LineLayer {
  std::vector<Point> points;  // a polyline; a NaN point starts a new piece
  Color color = kBlack;
  double width = 1.5;  // px (pt in SVG/PDF)
  bool dashed = false;
  std::string legend;  // empty: no legend entry
};

struct ScatterLayer {
  std::vector<Point> points;
  Color color = kBlack;
  double radius = 3.0;  // px
  std::string legend;
};

struct HeatMapLayer {
  Grid grid;
  std::vector<double> values;  // grid.cells() values; NaN cells are left empty
  double lo = 0.0, hi = 1.0;   // values mapped to the ends of the scale
  ColorScale scale = ColorScale::viridis();
  std::string legend;  // e.g. "spectral radius"; the entry shows the scale and lo..hi
};

struct RegionLayer {
  Grid grid;
  std::vector<int> values;  // grid.cells() classes
  std::function<Color(int)> color;
  // Text printed at the middle of each connected region of one class that covers at least
  // label_min_cells cells (and 1/150 of the grid); an empty text prints nothing.
  std::function<std::string(int)> label;
  int label_min_cells = 4;
  Color label_color = kBlack;
  std::vector<LegendEntry> legend;  // the classes worth a legend entry
};

}  // namespace balance::figures
