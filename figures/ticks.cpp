#include "figures/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace balance::figures {

double niceStep(double span, int target) {
  if (!(span > 0.0) || !std::isfinite(span) || target < 1) {
    throw std::invalid_argument("ticks need a finite positive span and at least one tick");
  }
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0}) {
    // The tolerance keeps span / target = 2.5 exactly (0.25 * 10 in binary) on 2.5.
    if (m * p >= raw * (1.0 - 1e-12)) return m * p;
  }
  return 10.0 * p;
}

int stepDigits(double step) {
  constexpr int kMaxDigits = 6;
  for (int d = 0; d < kMaxDigits; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) <= 1e-9 * std::max(1.0, scaled)) return d;
  }
  return kMaxDigits;
}

std::string tickLabel(double v, int digits) {
  const double half_unit = 0.5 * std::pow(10.0, -digits);
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, std::abs(v) < half_unit ? 0.0 : v);
  return b;
}

std::vector<Tick> niceTicks(double lo, double hi, int target) {
  if (!(lo < hi)) throw std::invalid_argument("an axis needs lo < hi");
  const double step = niceStep(hi - lo, target);
  const int digits = stepDigits(step);
  std::vector<Tick> ticks;
  // Integer multiples of the step, so a tick at zero is zero and not a rounding residue.
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  for (double k = k0; k <= k1; k += 1.0) {
    const double v = k * step;
    ticks.push_back({v, tickLabel(v, digits)});
  }
  return ticks;
}

}  // namespace balance::figures
