#include "figures/identify_figure.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "image/png_io.h"

namespace balance::figures {

namespace {

// At most this many points of the time series are drawn (a 60 s trial has 60 000 steps).
constexpr std::size_t kMaxLinePoints = 6000;

Figure timeSeries(const IdentifyPicture& p, int width, int height) {
  Figure f(width, height);
  f.setTitle(p.title);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : p.logged) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo < hi)) lo = -1, hi = 1;
  const double pad = 0.05 * (hi - lo);
  f.setX({"t [s]", p.t.empty() ? 0.0 : p.t.front(),
          p.t.size() > 1 ? p.t.back() : (p.t.empty() ? 1.0 : p.t.front() + 1.0)});
  f.setY({p.mv_label, lo - pad, hi + pad});
  const std::size_t step = std::max<std::size_t>(1, p.t.size() / kMaxLinePoints);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  LineLayer logged{{}, Color::rgb8(120, 120, 120), 1.0, false, "logged input"};
  LineLayer model{{}, Color::rgb8(200, 40, 30), 1.5, false, "model prediction (the fitted law)"};
  for (std::size_t i = 0; i < p.t.size(); i += step) {
    logged.points.push_back({p.t[i], p.logged[i]});
    model.points.push_back({p.t[i], std::isfinite(p.predicted[i]) ? p.predicted[i] : nan});
  }
  f.add(std::move(logged));
  f.add(std::move(model));
  return f;
}

}  // namespace

std::vector<Point> covarianceEllipse(const std::vector<Point>& points, double radius2) {
  std::vector<Point> out;
  const auto n = static_cast<double>(points.size());
  if (points.size() < 3) return out;
  double mx = 0, my = 0;
  for (const Point& q : points) mx += q.x / n, my += q.y / n;
  double sxx = 0, syy = 0, sxy = 0;
  for (const Point& q : points) {
    sxx += (q.x - mx) * (q.x - mx) / (n - 1);
    syy += (q.y - my) * (q.y - my) / (n - 1);
    sxy += (q.x - mx) * (q.y - my) / (n - 1);
  }
  // Eigen-decomposition of the 2 x 2 covariance.
  const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
  if (!(l2 > 1e-12 * l1)) return out;  // a degenerate (line) cloud has no ellipse
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const double a = std::sqrt(radius2 * l1), b = std::sqrt(radius2 * l2);
  for (int k = 0; k <= 96; ++k) {
    const double th = 2 * M_PI * k / 96;
    const double u = a * std::cos(th), v = b * std::sin(th);
    out.push_back({mx + u * std::cos(angle) - v * std::sin(angle),
                   my + u * std::sin(angle) + v * std::cos(angle)});
  }
  return out;
}

image::Image identifyImage(const IdentifyPicture& p, int width, int panel_height) {
  const Rendered top = timeSeries(p, width, panel_height).render();
  Figure chart = stabilityChartFigure(p.chart, {}, p.chart_labels, width, panel_height);
  if (!p.replicates.empty()) {
    chart.add(ScatterLayer{p.replicates, Color::rgb8(240, 170, 40), 2.0, "bootstrap replicates"});
  }
  const std::vector<Point> ellipse = covarianceEllipse(p.replicates);
  if (!ellipse.empty()) {
    chart.add(LineLayer{ellipse, Color::rgb8(240, 170, 40), 2.0, true, "95 % region"});
  }
  chart.add(ScatterLayer{{p.fit}, kBlack, 5.0, "the trial's fitted point"});
  if (!p.note.empty()) chart.setNote(p.note);
  const Rendered bottom = chart.render();
  image::Image out;
  out.width = width;
  out.height = top.image.height + bottom.image.height;
  out.rgba = top.image.rgba;
  out.rgba.insert(out.rgba.end(), bottom.image.rgba.begin(), bottom.image.rgba.end());
  return out;
}

void writeIdentifyPng(const std::string& path, const IdentifyPicture& p) {
  image::writePng(path, identifyImage(p));
}

}  // namespace balance::figures
