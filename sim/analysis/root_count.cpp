#include "sim/analysis/root_count.h"

#include <cmath>
#include <numbers>

namespace balance::sim {

namespace {

using C = std::complex<double>;

// Smallest |Delta| relative to the size of its terms below which a sample counts as a root
// on the axis.
constexpr double kOnAxisTol = 1e-10;

}  // namespace

std::optional<RootCount> countUnstableRoots(const Characteristic& ch, const Gains& g,
                                            const DelayKernel& kernel, double tau) {
  if (ch.type(g) != DelayType::Retarded) return std::nullopt;
  const Polynomial c = ch.delayedPolynomial(g);
  const int n = ch.P0.degree();
  RootCount out;
  double ratio = 0.0;  // |delayed part| / |P0| at the last sample
  const auto value = [&](double w, double* scale) {
    const C lam(0.0, w);
    const C p = ch.P0(lam);
    const C d = kernelTransform(kernel, tau, lam) * c(lam);
    *scale = std::abs(p) + std::abs(d);
    ratio = std::abs(d) / std::max(std::abs(p), 1e-300);
    return p + d;
  };
  double scale = 0.0;
  C prev = value(0.0, &scale);
  if (std::abs(prev) <= kOnAxisTol * scale) {
    out.on_axis = true;
    return out;
  }
  // Beyond omega_far the delayed part is below 1e-3 of P0, so arg Delta is within 1e-3 rad
  // of arg P0 and the rest of the change is arg P0's own (computed from its roots' geometry
  // by continuing the sampling until P0's phase settles at n pi/2 + const).
  double coef_sum = 0.0;
  for (double x : c.coefficients()) coef_sum += std::abs(x);
  double p0_low = 0.0;
  for (int k = 0; k < n; ++k) p0_low += std::abs(ch.P0[k]);
  const double lead = std::abs(ch.P0[n]);
  double w_far = 1.0;
  while (w_far < 1e8) {
    const double pn = lead * std::pow(w_far, n) - p0_low * std::pow(w_far, n - 1);
    const double dn = coef_sum * std::pow(w_far, std::max(0, c.degree()));
    if (w_far > 1.0 && pn > 1e3 * dn && lead * w_far > 1e3 * p0_low) break;
    w_far *= 1.5;
  }
  // Step small against the delay's phase rate (tau rad per unit omega) and the frequency.
  double total = 0.0;
  double w = 0.0;
  const double base_step = std::min(0.02 / std::max(tau, 1e-6), 0.01 * std::max(1.0, w_far) / 64);
  while (w < w_far) {
    double step = std::min(base_step, std::max(1e-6, 0.01 * w + 1e-3));
    // Where the delayed part is small against P0, arg Delta is arg P0 to within 0.1 rad and
    // cannot wind: the sampling may stride (5 % of omega).
    if (ratio < 0.1 && w > 1.0) step = std::max(step, 0.05 * w);
    double w_next = std::min(w + step, w_far);
    C next = value(w_next, &scale);
    // Refine until the phase moves less than 0.5 rad between samples.
    while (std::abs(std::arg(next / prev)) > 0.5 && w_next - w > 1e-12) {
      w_next = w + (w_next - w) / 4;
      next = value(w_next, &scale);
    }
    if (std::abs(next) <= kOnAxisTol * scale) {
      out.on_axis = true;
      return out;
    }
    total += std::arg(next / prev);
    prev = next;
    w = w_next;
  }
  // Past w_far, arg Delta follows arg P0, which tends to arg(lead) + n pi/2.
  const double target = std::arg(C(ch.P0[n], 0.0) * std::pow(C(0.0, 1.0), n));
  double rest = target - std::arg(prev);
  rest = std::remainder(rest, 2 * std::numbers::pi);
  total += rest;
  const double N = n / 2.0 - total / std::numbers::pi;
  out.unstable = static_cast<int>(std::lround(N));
  return out;
}

}  // namespace balance::sim
