#include "figures/rt_figure.h"

#include <algorithm>
#include <cmath>

namespace balance::figures {

Figure rtHistogramFigure(const RtPicture& p, int width, int height) {
  Figure f(width, height);
  f.setTitle(p.title);
  double lo = 0.0, hi = 1.0;
  if (!p.rts.empty()) {
    lo = std::floor(*std::min_element(p.rts.begin(), p.rts.end()) / p.bin) * p.bin;
    hi = (std::floor(*std::max_element(p.rts.begin(), p.rts.end()) / p.bin) + 1.0) * p.bin;
  }
  const int bins = std::max(1, static_cast<int>(std::lround((hi - lo) / p.bin)));
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (double v : p.rts) {
    const int b = std::clamp(static_cast<int>(std::floor((v - lo) / p.bin)), 0, bins - 1);
    ++count[static_cast<std::size_t>(b)];
  }
  const double n = std::max<double>(1.0, static_cast<double>(p.rts.size()));
  double top = 0.0;
  LineLayer bars{{}, Color::rgb8(60, 60, 60), 1.5, false, "valid RTs (density, 20 ms bins)"};
  bars.points.push_back({lo, 0.0});
  for (int b = 0; b < bins; ++b) {
    const double d = count[static_cast<std::size_t>(b)] / (n * p.bin);
    top = std::max(top, d);
    bars.points.push_back({lo + b * p.bin, d});
    bars.points.push_back({lo + (b + 1) * p.bin, d});
  }
  bars.points.push_back({hi, 0.0});
  const sim::ExGaussianFit& fit = p.summary.fit;
  const double pad = 0.1 * (hi - lo);
  const double x0 = std::max(0.0, lo - pad), x1 = hi + pad;
  LineLayer curve{{}, Color::rgb8(30, 80, 200), 2.0, false, "ex-Gaussian fit (ML)"};
  if (fit.ok) {
    for (int i = 0; i <= 300; ++i) {
      const double x = x0 + (x1 - x0) * i / 300.0;
      const double d = std::exp(sim::exGaussianLogPdf(x, fit.mu, fit.sigma, fit.tau));
      top = std::max(top, d);
      curve.points.push_back({x, d});
    }
  }
  f.setX({"reaction time [s]", x0, x1});
  f.setY({"density [1/s]", 0.0, top > 0 ? 1.08 * top : 1.0});
  f.add(std::move(bars));
  if (fit.ok) f.add(std::move(curve));
  if (p.summary.n > 0) {
    f.add(LineLayer{{{p.summary.median, 0.0}, {p.summary.median, 1.08 * top}},
                    Color::rgb8(200, 40, 30),
                    1.5,
                    true,
                    "median"});
  }
  return f;
}

}  // namespace balance::figures
