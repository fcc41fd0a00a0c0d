#include "sim/analysis/argument_count.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace balance::sim {

namespace {

using C = std::complex<double>;
constexpr double kOnLineTol = 1e-12;

// Radius beyond which |R| <= rho |Q| on the closed right half-plane (coefficient bounds).
double dominanceRadius(const QuasiPolynomial& f, double rho) {
  const int n = f.Q.degree();
  const int m = f.R.degree();
  const auto ok = [&](double r) {
    double q = std::abs(f.Q[n]) * std::pow(r, n);
    for (int k = 0; k < n; ++k) q -= std::abs(f.Q[k]) * std::pow(r, k);
    double s = 0.0;
    for (int k = 0; k <= m; ++k) s += std::abs(f.R[k]) * std::pow(r, k);
    return q > 0.0 && s <= rho * q;
  };
  double r = 1.0;
  while (!ok(r) && r < 1e200) r *= 1.5;
  return r;
}

}  // namespace

ArgumentCount countRootsRightOf(const QuasiPolynomial& f0, double sigma) {
  ArgumentCount out;
  const QuasiPolynomial f = f0.shifted(sigma);
  const int n = f.Q.degree();
  if (n < 0) {
    out.valid = false;
    return out;
  }
  const bool has_delay = !f.R.isZero();
  if (has_delay && f.R.degree() > n) {
    out.right = -1;  // advanced
    return out;
  }
  double rho = 0.5;
  if (has_delay && f.R.degree() == n) {
    const double ratio = std::abs(f.R[n] / f.Q[n]);
    if (ratio >= 1.0) {
      out.right = -1;  // a neutral chain right of sigma
      return out;
    }
    rho = 0.5 * (1.0 + ratio);
  }
  std::vector<C> zq = f.Q.roots();
  double zmax = 0.0;
  for (const C& z : zq) zmax = std::max(zmax, std::abs(z));
  const double Omega = std::max({has_delay ? dominanceRadius(f, rho) : 1.0, 2.0 * zmax + 1.0, 1.0});

  // B: arg change along the imaginary axis, 0 -> Omega.
  const auto value = [&](double w) { return f(C(0.0, w)); };
  C prev = value(0.0);
  if (std::abs(prev) <= kOnLineTol * f.scale(C(0.0, 0.0))) {
    out.on_line = true;
    return out;
  }
  const double h = f.h;
  const double base = has_delay && h > 0.0 ? std::min(0.2 / h, Omega / 64) : Omega / 64;
  double B = 0.0;
  double w = 0.0;
  int samples = 1;
  double step = base;
  // The phase moves at most at rate |f'/f| (d/d omega of log f(i omega)): steps stay below
  // 0.2 rad of it, so crowded roots near the line cannot wrap the phase between samples.
  const auto rateLimit = [&](double at) {
    std::complex<double> d[3];
    f.derivatives(C(0.0, at), d);
    const double rate = std::abs(d[1] / d[0]);
    return rate > 0.0 && std::isfinite(rate) ? 0.2 / rate : base;
  };
  while (w < Omega) {
    step = std::min(step, rateLimit(w));
    const double wn = std::min(w + step, Omega);
    const C next = value(wn);
    ++samples;
    if (std::abs(next) <= kOnLineTol * f.scale(C(0.0, wn))) {
      out.on_line = true;
      out.samples = samples;
      return out;
    }
    const double dphi = std::arg(next / prev);
    if (std::abs(dphi) > 0.4 && step > 1e-12 * (1.0 + w)) {
      step *= 0.25;
      continue;
    }
    B += dphi;
    prev = next;
    w = wn;
    // Grow back towards the base step (and beyond it where the phase is slow).
    step = std::min(std::max(step * 2.0, base), std::max(base, 0.05 * w));
    if (has_delay) step = std::min(step, base);
  }
  // A: the quarter circle, exactly.
  double A = 0.0;
  const C top(0.0, Omega), right(Omega, 0.0);
  for (const C& z : zq) A += std::arg(top - z) - std::arg(right - z);
  if (has_delay) {
    const auto T = [&](C mu) { return 1.0 + std::exp(-mu * h) * f.R(mu) / f.Q(mu); };
    A += std::arg(T(top)) - std::arg(T(right));
  }
  const double N = (A - B) / std::numbers::pi;
  out.samples = samples;
  out.right = static_cast<int>(std::lround(N));
  out.valid = std::abs(N - out.right) < 0.2 && out.right >= 0;
  return out;
}

}  // namespace balance::sim
