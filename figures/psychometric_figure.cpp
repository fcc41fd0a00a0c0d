#include "figures/psychometric_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace balance::figures {

namespace {

constexpr double kZ95 = 1.959963984540054;  // the normal law's 97.5 % point
constexpr int kCurvePoints = 400;

}  // namespace

sim::PsychometricInterval wilsonInterval(int k, int n) {
  if (n <= 0) return {};
  const double p = static_cast<double>(k) / n, z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = kZ95 / (1.0 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Figure psychometricFigure(const PsychometricPicture& p, int width, int height) {
  Figure f(width, height);
  f.setTitle(p.title);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& l : p.levels) lo = std::min(lo, l.x), hi = std::max(hi, l.x);
  for (double v : {p.threshold50.lo, p.threshold50.hi, p.fit.threshold50}) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  for (double v : p.staircase_estimates) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo < hi)) lo -= 0.5, hi += 0.5;
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  if (p.fit.shape.model == sim::PsychometricModel::Weibull) lo = std::max(lo, 0.0);
  f.setX({p.x_label, lo, hi});
  f.setY({"proportion of successes", -0.02, 1.02});

  const double nan = std::numeric_limits<double>::quiet_NaN();
  LineLayer curve{{},
                  Color::rgb8(30, 80, 200),
                  2.0,
                  false,
                  std::string(sim::psychometricModelName(p.fit.shape.model)) + " fit"};
  for (int i = 0; i <= kCurvePoints; ++i) {
    const double x = lo + (hi - lo) * i / kCurvePoints;
    curve.points.push_back({x, sim::successProbability(p.fit.shape, p.fit.guess, p.fit.lapse, x)});
  }
  f.add(std::move(curve));

  LineLayer bars{{}, Color::rgb8(90, 90, 90), 1.5, false, "95 % binomial interval"};
  ScatterLayer points{{}, kBlack, 4.5, "data (proportion at a level)"};
  for (const auto& l : p.levels) {
    const sim::PsychometricInterval w = wilsonInterval(l.k, l.n);
    bars.points.push_back({l.x, w.lo});
    bars.points.push_back({l.x, w.hi});
    bars.points.push_back({nan, nan});
    points.points.push_back({l.x, static_cast<double>(l.k) / l.n});
  }
  f.add(std::move(bars));
  f.add(std::move(points));

  const double y50 = p.fit.guess + (1.0 - p.fit.guess - p.fit.lapse) * 0.5;
  f.add(LineLayer{{{p.fit.threshold50, -0.02}, {p.fit.threshold50, 1.02}},
                  Color::rgb8(200, 40, 30),
                  1.5,
                  false,
                  "50 % threshold (of F)"});
  if (std::isfinite(p.threshold50.lo) && std::isfinite(p.threshold50.hi)) {
    f.add(LineLayer{{{p.threshold50.lo, y50}, {p.threshold50.hi, y50}},
                    Color::rgb8(200, 40, 30),
                    5.0,
                    false,
                    "its 95 % bootstrap interval"});
  }
  if (!p.staircase_estimates.empty()) {
    LineLayer st{{}, Color::rgb8(30, 150, 60), 1.5, true, "staircase estimate (reversals)"};
    for (double v : p.staircase_estimates) {
      st.points.push_back({v, -0.02});
      st.points.push_back({v, 1.02});
      st.points.push_back({nan, nan});
    }
    f.add(std::move(st));
  }
  if (!p.note.empty()) f.setNote(p.note);
  return f;
}

}  // namespace balance::figures
