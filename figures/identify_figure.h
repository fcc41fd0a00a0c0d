#pragma once
// The picture of a subject identification (`balancelab analyze identify --png`): on top, the
// logged input (the subject's output, mv units) against the fitted model's prediction over
// time; below, the stability chart at the fitted delay (regions shaded by unstable-root count,
// as stabilityChartFigure draws them) with the trial's point and its 95 % region: the
// bootstrap replicates as a cloud and the ellipse of their covariance that holds 95 % of a
// normal law (Mahalanobis radius^2 = chi-square(2) 95 % point 5.991).

#include <string>
#include <vector>

#include "figures/figure.h"
#include "figures/stability_figures.h"
#include "image/image.h"
#include "sim/analysis/stability_chart.h"

namespace balance::figures {

struct IdentifyPicture {
  std::string title;
  // Top: the time series (same length), NaN where the model has no prediction.
  std::vector<double> t, logged, predicted;
  std::string mv_label;  // "mv_cmd [N]"
  // Bottom: the chart and the point.
  sim::ChartResult chart;
  PictureLabels chart_labels;
  Point fit;
  std::vector<Point> replicates;
  std::string note;
};

// The two panels, each `width` x `panel_height`, one above the other.
image::Image identifyImage(const IdentifyPicture& p, int width = kChartWidth,
                           int panel_height = 560);
// As identifyImage, written as PNG (image/png_io.h). Throws std::runtime_error naming the file.
void writeIdentifyPng(const std::string& path, const IdentifyPicture& p);

// The 95 % ellipse of points' covariance as a closed polyline (empty for fewer than 3 points
// or a degenerate cloud).
std::vector<Point> covarianceEllipse(const std::vector<Point>& points, double radius2 = 5.991);

}  // namespace balance::figures
