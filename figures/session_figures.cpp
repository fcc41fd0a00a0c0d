#include "figures/session_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace balance::figures {

namespace {

const Color kSuccess = Color::rgb8(30, 150, 60);
const Color kFailure = Color::rgb8(200, 40, 30);

std::pair<double, double> spanOf(const std::vector<TrialMark>& v, double TrialMark::*m) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const TrialMark& t : v) lo = std::min(lo, t.*m), hi = std::max(hi, t.*m);
  if (!(lo < hi)) lo -= 0.5, hi += 0.5;
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

}  // namespace

Figure survivalFigure(const std::string& title, const std::string& x_label,
                      const std::vector<TrialMark>& trials, double duration, int width,
                      int height) {
  Figure f(width, height);
  f.setTitle(title);
  const auto [lo, hi] = spanOf(trials, &TrialMark::x);
  f.setX({x_label, lo, hi});
  double top = duration;
  for (const TrialMark& t : trials) top = std::max(top, t.y);
  f.setY({"survival time [s]", 0.0, 1.05 * std::max(top, 1e-3)});
  ScatterLayer ok{{}, kSuccess, 4.5, "succeeded"}, fell{{}, kFailure, 4.5, "failed"};
  for (const TrialMark& t : trials) (t.success ? ok : fell).points.push_back({t.x, t.y});
  if (duration > 0) {
    f.add(LineLayer{
        {{lo, duration}, {hi, duration}}, Color::rgb8(120, 120, 120), 1.0, true, "trial length"});
  }
  f.add(std::move(ok));
  f.add(std::move(fell));
  return f;
}

Figure staircaseTrackFigure(const std::string& title, const std::string& y_label,
                            const std::vector<TrialMark>& trials, double estimate, int width,
                            int height) {
  Figure f(width, height);
  f.setTitle(title);
  const auto [xl, xh] = spanOf(trials, &TrialMark::x);
  auto [yl, yh] = spanOf(trials, &TrialMark::y);
  if (std::isfinite(estimate)) yl = std::min(yl, estimate), yh = std::max(yh, estimate);
  f.setX({"trial of the staircase", xl, xh});
  f.setY({y_label, yl, yh});
  LineLayer track{{}, Color::rgb8(90, 90, 90), 1.5, false, ""};
  ScatterLayer ok{{}, kSuccess, 4.5, "succeeded"}, fell{{}, kFailure, 4.5, "failed"};
  ScatterLayer rev{{}, Color::rgb8(30, 80, 200), 8.0, "reversal"};
  for (const TrialMark& t : trials) {
    track.points.push_back({t.x, t.y});
    if (t.reversal) rev.points.push_back({t.x, t.y});
    (t.success ? ok : fell).points.push_back({t.x, t.y});
  }
  f.add(std::move(track));
  if (!rev.points.empty()) f.add(std::move(rev));
  f.add(std::move(ok));
  f.add(std::move(fell));
  if (std::isfinite(estimate)) {
    f.add(LineLayer{{{xl, estimate}, {xh, estimate}},
                    Color::rgb8(30, 80, 200),
                    1.5,
                    true,
                    "estimate (mean of the last reversals)"});
  }
  return f;
}

}  // namespace balance::figures
