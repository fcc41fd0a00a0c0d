#include "sim/analysis/quasi_polynomial.h"

#include <cmath>

namespace balance::sim {

using C = std::complex<double>;

double LoopDelay::discreteDelay() const {
  return kernel.kind == DelayKernel::Kind::Discrete ? tau + dead_time : dead_time;
}

C LoopDelay::transform(C lambda) const {
  return kernelTransform(kernel, tau, lambda) * std::exp(-lambda * dead_time);
}

Polynomial kernelDenominator(const DelayKernel& k, double tau) {
  if (k.kind == DelayKernel::Kind::Discrete) return Polynomial{1.0};
  const Polynomial lag{1.0, tau / k.n};
  Polynomial L{1.0};
  for (int i = 0; i <= k.n; ++i) L = L * lag;
  return L;
}

DelayType QuasiPolynomial::type() const {
  if (polynomial()) return DelayType::Retarded;
  const int n = Q.degree(), m = R.degree();
  if (m < n) return DelayType::Retarded;
  return m == n ? DelayType::Neutral : DelayType::Advanced;
}

double QuasiPolynomial::neutralRatio() const {
  if (type() != DelayType::Neutral) return 0.0;
  return std::abs(R[R.degree()] / Q[Q.degree()]);
}

C QuasiPolynomial::operator()(C lambda) const {
  if (R.isZero()) return Q(lambda);
  return Q(lambda) + std::exp(-lambda * h) * R(lambda);
}

void QuasiPolynomial::derivatives(C lambda, C d[3]) const {
  // Horner for a polynomial and its first two derivatives at once.
  const auto horner = [&](const Polynomial& p, C out[3]) {
    out[0] = out[1] = out[2] = 0.0;
    const auto& c = p.coefficients();
    for (auto it = c.rbegin(); it != c.rend(); ++it) {
      out[2] = out[2] * lambda + out[1];
      out[1] = out[1] * lambda + out[0];
      out[0] = out[0] * lambda + *it;
    }
    out[2] *= 2.0;
  };
  C q[3], r[3];
  horner(Q, q);
  d[0] = q[0];
  d[1] = q[1];
  d[2] = q[2];
  if (R.isZero()) return;
  horner(R, r);
  // (e^(-lambda h) R)' = e^(-lambda h) (R' - h R), '' = e^(-lambda h) (R'' - 2h R' + h^2 R).
  const C e = std::exp(-lambda * h);
  d[0] += e * r[0];
  d[1] += e * (r[1] - h * r[0]);
  d[2] += e * (r[2] - 2.0 * h * r[1] + h * h * r[0]);
}

double QuasiPolynomial::scale(C lambda) const {
  const double a = std::abs(lambda);
  const auto absPoly = [a](const Polynomial& p) {
    double s = 0.0;
    const auto& c = p.coefficients();
    for (auto it = c.rbegin(); it != c.rend(); ++it) s = s * a + std::abs(*it);
    return s;
  };
  double s = absPoly(Q);
  if (!R.isZero()) s += std::exp(-lambda.real() * h) * absPoly(R);
  return s;
}

namespace {

// p(sigma + mu) as a polynomial in mu: coefficient k is p^(k)(sigma) / k!.
Polynomial taylorShift(const Polynomial& p, double sigma) {
  const int n = p.degree();
  if (n < 0) return {};
  std::vector<double> c = p.coefficients();
  // Repeated synthetic division (Horner's shift), exact in structure and stable for small n.
  for (int k = 0; k < n; ++k) {
    for (int j = n - 1; j >= k; --j) c[j] += sigma * c[j + 1];
  }
  return Polynomial(std::move(c));
}

}  // namespace

QuasiPolynomial QuasiPolynomial::shifted(double sigma) const {
  QuasiPolynomial s;
  s.h = h;
  s.Q = taylorShift(Q, sigma);
  if (!R.isZero()) s.R = taylorShift(R, sigma) * std::exp(-sigma * h);
  return s;
}

QuasiPolynomial closedLoop(const Characteristic& ch, const Gains& g, const LoopDelay& d) {
  QuasiPolynomial f;
  const Polynomial c = ch.delayedPolynomial(g);
  const Polynomial L = kernelDenominator(d.kernel, d.tau);
  f.h = d.discreteDelay();
  if (f.h == 0.0) {
    f.Q = ch.P0 * L + c;
  } else {
    f.Q = ch.P0 * L;
    f.R = c;
  }
  return f;
}

}  // namespace balance::sim
