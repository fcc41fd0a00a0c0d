#pragma once
// Pictures of stability charts and simulation sweeps, in the style of the papers' figures:
// regions shaded by the number of unstable roots (the stable region darkest), the count
// printed inside each sizeable region, D-curves drawn over it (omega > 0 blue, omega = 0
// red), axes with ticks and labels with units.

#include <string>
#include <vector>

#include "sim/analysis/dcurves.h"
#include "sim/analysis/stability_chart.h"
#include "sim/analysis/sweep.h"

namespace balance::app {

struct PictureLabels {
  std::string title;
  std::string x;  // "Px [N/m]"
  std::string y;
};

// Throws std::runtime_error if the file cannot be written.
void writeChartPng(const std::string& path, const sim::ChartResult& chart,
                   const std::vector<sim::DCurve>& curves, const PictureLabels& labels);

// Sweep classes shaded (rest dark green, bounded light green, transient grey, falls white),
// the linear stability boundary (spectral radius 1) in green.
void writeSweepPng(const std::string& path, const sim::SweepResult& sweep,
                   const PictureLabels& labels);

}  // namespace balance::app
