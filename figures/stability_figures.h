#pragma once
// Figures of stability charts and simulation sweeps, in the style of the papers' figures:
// regions shaded by the number of unstable roots (the stable region darkest), the count
// printed inside each sizeable region, D-curves drawn over it (omega > 0 blue, omega = 0
// red); sweeps shaded by the class of each point with the linear stability boundary.

#include <string>
#include <vector>

#include "figures/figure.h"
#include "sim/analysis/dcurves.h"
#include "sim/analysis/delay_volume.h"
#include "sim/analysis/stability_chart.h"
#include "sim/analysis/sweep.h"

namespace balance::figures {

struct PictureLabels {
  std::string title;
  std::string x;  // "Px [N/m]"
  std::string y;
};

// The size `analyze chart` and `analyze sweep` draw at (px; pt in SVG/PDF).
inline constexpr int kChartWidth = 900, kChartHeight = 700;

// Each cell is the chart's point with half a grid step around it; the axes span the cells.
Figure stabilityChartFigure(const sim::ChartResult& chart, const std::vector<sim::DCurve>& curves,
                            const PictureLabels& labels, int width = kChartWidth,
                            int height = kChartHeight);

// Sweep classes shaded (rest dark green, bounded light green, transient grey, falls white),
// the linear stability boundary (spectral radius 1) in green along the cell edges.
Figure sweepFigure(const sim::SweepResult& sweep, const PictureLabels& labels,
                   int width = kChartWidth, int height = kChartHeight);

// A delay volume's critical-delay map: each (x, y) cell coloured by its critical delay (s) on
// the delays' range, cells stable at no delay left empty, cells stable at the last delay
// outlined as ">= last".
Figure criticalDelayFigure(const sim::VolumeResult& volume, const PictureLabels& labels,
                           int width = kChartWidth, int height = kChartHeight);

}  // namespace balance::figures
