#include "sim/analysis/multiple_root.h"

#include <Eigen/LU>
#include <cmath>

namespace balance::sim {

namespace {

double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

double factorial(int n) {
  double r = 1.0;
  for (int i = 2; i <= n; ++i) r *= i;
  return r;
}

// The m x m matrix taking the active gains to the coefficients of c(lambda).
Eigen::MatrixXd coefficientMatrix(const Characteristic& ch) {
  const int m = static_cast<int>(ch.terms.size());
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(m, m);
  for (int g = 0; g < m; ++g) {
    for (int j = 0; j < m; ++j) G(j, g) = ch.terms[g].B[j];
  }
  return G;
}

}  // namespace

std::string multipleRootObstacle(const Characteristic& ch) {
  const int m = static_cast<int>(ch.terms.size());
  if (m == 0) return "no active gains";
  for (const auto& t : ch.terms) {
    if (t.B.degree() >= m) {
      return "the delayed term has degree " + std::to_string(t.B.degree()) + " >= the number of gains " +
             std::to_string(m) + ": the gains cannot make it an arbitrary polynomial";
    }
  }
  if (ch.P0.degree() < m) return "the delayed term's degree reaches P0's (not retarded)";
  const Eigen::MatrixXd G = coefficientMatrix(ch);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(G);
  if (lu.rank() < m) return "the gains do not span every polynomial of degree < " + std::to_string(m);
  return {};
}

std::optional<MultipleRootDesign> maximalMultiplicityDesign(const Characteristic& ch, double tau) {
  if (!multipleRootObstacle(ch).empty() || !(tau > 0.0)) return std::nullopt;
  const int m = static_cast<int>(ch.terms.size());
  std::vector<Polynomial> dP0(m + 1);
  for (int i = 0; i <= m; ++i) dP0[i] = ch.P0.derivative(i);
  // h^(m)(s) e^(-s tau) as a polynomial in s.
  Polynomial F;
  for (int i = 0; i <= m; ++i) F = F + dP0[i] * (binomial(m, i) * std::pow(tau, m - i));
  const std::vector<double> s_roots = F.realRoots();
  if (s_roots.empty()) return std::nullopt;
  auto d = multipleRootDesignAt(ch, tau, s_roots.back());
  if (d) d->multiplicity = m + 1;
  return d;
}

std::optional<MultipleRootDesign> multipleRootDesignAt(const Characteristic& ch, double tau,
                                                       double s) {
  if (!multipleRootObstacle(ch).empty() || !(tau >= 0.0) || !std::isfinite(s)) return std::nullopt;
  const int m = static_cast<int>(ch.terms.size());
  std::vector<Polynomial> dP0(m);
  for (int i = 0; i < m; ++i) dP0[i] = ch.P0.derivative(i);
  // Taylor coefficients h^(k)(s), k < m, then c(lambda) = -sum h_k (lambda - s)^k / k!.
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m);
  for (int k = 0; k < m; ++k) {
    double hk = 0.0;
    for (int i = 0; i <= k; ++i) hk += binomial(k, i) * std::pow(tau, k - i) * dP0[i](s);
    hk *= std::exp(s * tau);
    // (lambda - s)^k = sum_j C(k, j) lambda^j (-s)^(k-j)
    for (int j = 0; j <= k; ++j) c[j] -= hk / factorial(k) * binomial(k, j) * std::pow(-s, k - j);
  }
  const Eigen::VectorXd x = coefficientMatrix(ch).fullPivLu().solve(c);
  MultipleRootDesign d;
  d.s = s;
  d.multiplicity = m;
  for (int g = 0; g < m; ++g) {
    const auto& t = ch.terms[g];
    (t.order == 0 ? d.gains.P : d.gains.D)[t.coordinate] = x[g];
  }
  return d;
}

std::vector<double> multipleRootAtZeroDelays(const Characteristic& ch) {
  if (!multipleRootObstacle(ch).empty()) return {};
  const int m = static_cast<int>(ch.terms.size());
  // sum_i C(m, i) i! p_i tau^(m - i): coefficient of tau^(m-i) is C(m, i) i! p_i.
  std::vector<double> coef(m + 1, 0.0);
  for (int i = 0; i <= m; ++i) coef[m - i] = binomial(m, i) * factorial(i) * ch.P0[i];
  std::vector<double> out;
  for (double t : Polynomial(coef).realRoots()) {
    if (t > 0.0) out.push_back(t);
  }
  return out;
}

}  // namespace balance::sim
