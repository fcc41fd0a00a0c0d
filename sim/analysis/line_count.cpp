#include "sim/analysis/line_count.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/spec_error.h"

namespace balance::sim {

namespace {

using C = std::complex<double>;
constexpr double kOnLineTol = 1e-12;

double absSum(const Polynomial& p, double r) {
  double s = 0.0;
  const auto& c = p.coefficients();
  for (auto it = c.rbegin(); it != c.rend(); ++it) s = s * r + std::abs(*it);
  return s;
}

// |q_n| r^n - sum_{k<n} |q_k| r^k: a lower bound on |Q| on |mu| = r.
double lowerBound(const Polynomial& q, double r) {
  const int n = q.degree();
  double v = std::abs(q[n]) * std::pow(r, n);
  for (int k = 0; k < n; ++k) v -= std::abs(q[k]) * std::pow(r, k);
  return v;
}

}  // namespace

LineCounter::LineCounter(const std::vector<QuasiPolynomial>& corners, double sigma, Polynomial dR)
    : sigma_(sigma), dR_(std::move(dR)) {
  if (corners.empty()) throw SpecError("line counter: no corner functions");
  const QuasiPolynomial& f0 = corners.front();
  h_ = f0.h;
  Q_ = f0.Q;
  const QuasiPolynomial s0 = f0.shifted(sigma);
  const Polynomial& q = s0.Q;
  // Coefficient-wise largest |r_k| of the shifted R over the corners: affine in the gains,
  // so no point of the rectangle has a larger one.
  std::vector<double> env;
  for (const auto& f : corners) {
    if (f.h == 0.0 || f.R.degree() >= f.Q.degree() || f.h != h_ ||
        f.Q.coefficients() != Q_.coefficients())
      throw SpecError("line counter: the corners must be retarded and share Q and h");
    const QuasiPolynomial s = f.shifted(sigma);
    env.resize(std::max<std::size_t>(env.size(), s.R.coefficients().size()), 0.0);
    for (int k = 0; k <= s.R.degree(); ++k) env[k] = std::max(env[k], std::abs(s.R[k]));
  }
  const Polynomial envelope(env);
  const auto ok = [&](double r) {
    const double lo = lowerBound(q, r);
    return lo > 0.0 && absSum(envelope, r) <= rho_ * lo;
  };
  double r = 1.0;
  while (!ok(r) && r < 1e200) r *= 1.5;
  double zmax = 0.0;
  const std::vector<C> zq = q.roots();
  for (const C& z : zq) zmax = std::max(zmax, std::abs(z));
  omega_ = std::max({r, 2.0 * zmax + 1.0, 1.0});
  q_at_omega_ = lowerBound(q, omega_);
  const C top(0.0, omega_), right(omega_, 0.0);
  for (const C& z : zq) arc_q_ += std::arg(top - z) - std::arg(right - z);
}

std::optional<LineCount> LineCounter::count(const QuasiPolynomial& f) const {
  if (f.h != h_ || f.polynomial() || f.type() != DelayType::Retarded ||
      f.Q.coefficients() != Q_.coefficients())
    return std::nullopt;
  const QuasiPolynomial s = f.shifted(sigma_);
  if (!(absSum(s.R, omega_) <= rho_ * q_at_omega_)) return std::nullopt;  // outside the envelope
  const double h = h_;
  const double Omega = omega_;
  // f and d f / d lambda on the line, lambda = sigma + i omega: Horner for Q, R and their
  // derivatives. e^(-lambda h) = e^(-sigma h) e^(-i omega h) is carried along the walk and
  // turned by e^(-i step h) per step (precomputed for the usual step): no sincos per sample.
  const auto& qc = f.Q.coefficients();
  const auto& rc = f.R.coefficients();
  const auto& dc = dR_.coefficients();
  double reach2 = std::numeric_limits<double>::infinity();  // min |Delta|^2 / |e dR|^2
  const auto eval = [&](double w, C e, C* d1) {
    const C lam(sigma_, w);
    C q = 0.0, dq = 0.0, r = 0.0, dr = 0.0;
    for (auto it = qc.rbegin(); it != qc.rend(); ++it) {
      dq = dq * lam + q;
      q = q * lam + *it;
    }
    for (auto it = rc.rbegin(); it != rc.rend(); ++it) {
      dr = dr * lam + r;
      r = r * lam + *it;
    }
    C p = 0.0;
    for (auto it = dc.rbegin(); it != dc.rend(); ++it) p = p * lam + *it;
    *d1 = dq + e * (dr - h * r);
    const C v = q + e * r;
    reach2 = std::min(reach2, std::norm(v) / std::norm(e * p));
    return v;
  };
  // |f| <= 1e-12 of the size of its terms (argument_count.cpp's test); that size is at most
  // its value at |mu| = Omega, so the exact one is needed only below that.
  const double coarse = kOnLineTol * (absSum(s.Q, Omega) + absSum(s.R, Omega));
  const auto onLine = [&](double w, C v) {
    if (std::norm(v) > coarse * coarse) return false;
    return std::abs(v) <= kOnLineTol * s.scale(C(0.0, w));
  };
  const double base = std::min(0.2 / h, Omega / 64);
  const C base_turn = std::polar(1.0, -base * h);
  const double tan_max = std::tan(0.4);
  C e = std::exp(-sigma_ * h);
  C d1;
  const C first = eval(0.0, e, &d1);
  if (onLine(0.0, first)) return std::nullopt;
  C prev = first;
  // The phase is summed as arg(last) - arg(first) + 2 pi (times f crossed the negative real
  // axis upwards in phase): with every step's turn below 0.4 rad (checked without atan2), a
  // sign change of Im f with Re f < 0 is such a crossing.
  int wraps = 0;
  double w = 0.0;
  double step = base;
  // |f'/f|^2 at the current point (d/d omega of log f(sigma + i omega) has modulus |f'/f|):
  // steps stay below 0.2 rad of phase at that rate, as in argument_count.cpp.
  double rate2 = std::norm(d1) / std::norm(prev);
  while (w < Omega) {
    if (rate2 * step * step > 0.04 && std::isfinite(rate2)) step = 0.2 / std::sqrt(rate2);
    const bool full = step == base && w + step < Omega;  // the precomputed turn applies
    const double wn = std::min(w + step, Omega);
    const C en = e * (full ? base_turn : std::polar(1.0, -(wn - w) * h));
    const C next = eval(wn, en, &d1);
    if (onLine(wn, next)) return std::nullopt;
    const C turn = next * std::conj(prev);
    if (!(turn.real() > 0.0 && std::abs(turn.imag()) <= tan_max * turn.real())) {
      if (step > 1e-12 * (1.0 + w)) {
        step *= 0.25;
        continue;
      }
      return std::nullopt;  // argument_count.cpp would take a turn it cannot resolve
    }
    if (prev.real() < 0.0 && (prev.imag() >= 0.0) != (next.imag() >= 0.0))
      wraps += prev.imag() >= 0.0 ? 1 : -1;
    prev = next;
    e = en;
    w = wn;
    rate2 = std::norm(d1) / std::norm(next);
    step = base;  // argument_count.cpp's growth rule, capped at the base step with a delay
  }
  const double B = std::arg(prev) - std::arg(first) + 2.0 * std::numbers::pi * wraps;
  // A: the quarter circle, Q's part shared, T = 1 + e^(-lambda h) R / Q per point.
  const auto T = [&](C mu) {
    const C lam = C(sigma_, 0.0) + mu;
    return 1.0 + std::exp(-lam * h) * f.R(lam) / f.Q(lam);
  };
  const C t_top = T(C(0.0, Omega)), t_right = T(C(Omega, 0.0));
  if (!(std::abs(t_top - 1.0) < 1.0) || !(std::abs(t_right - 1.0) < 1.0)) return std::nullopt;
  const double A = arc_q_ + std::arg(t_top) - std::arg(t_right);
  const double N = (A - B) / std::numbers::pi;
  const long right = std::lround(N);
  if (!(std::abs(N - static_cast<double>(right)) < 0.2) || right < 0) return std::nullopt;
  return LineCount{static_cast<int>(right), std::sqrt(reach2)};
}

}  // namespace balance::sim
