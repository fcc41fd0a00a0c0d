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

// The m x m matrix taking the gains to the coefficients of c(lambda) of degree < m.
Eigen::MatrixXd coefficientMatrix(const std::vector<Polynomial>& basis) {
  const int m = static_cast<int>(basis.size());
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(m, m);
  for (int g = 0; g < m; ++g) {
    for (int j = 0; j < m; ++j) G(j, g) = basis[g][j];
  }
  return G;
}

std::vector<Polynomial> basisOf(const Characteristic& ch) {
  std::vector<Polynomial> b;
  for (const auto& t : ch.terms) b.push_back(t.B);
  return b;
}

// g = e^(lambda h) H for the loop (see the header).
void plantSide(const Characteristic& ch, const LoopDelay& d, Polynomial* H, double* h) {
  *H = ch.P0 * kernelDenominator(d.kernel, d.tau);
  *h = d.discreteDelay();
}

Gains gainsFrom(const Characteristic& ch, const std::vector<double>& x) {
  Gains g;
  for (std::size_t i = 0; i < ch.terms.size(); ++i) {
    const auto& t = ch.terms[i];
    (t.order == 0 ? g.P : g.D)[t.coordinate] = x[i];
  }
  return g;
}

// F(s) = sum_i C(m, i) h^(m-i) H^(i)(s): g^(m)(s) e^(-s h).
Polynomial conditionPolynomial(const Polynomial& H, double h, int m) {
  Polynomial F;
  for (int i = 0; i <= m; ++i) F = F + H.derivative(i) * (binomial(m, i) * std::pow(h, m - i));
  return F;
}

}  // namespace

std::string multipleRootObstacle(const Characteristic& ch) {
  const int m = static_cast<int>(ch.terms.size());
  if (m == 0) return "no active gains";
  for (const auto& t : ch.terms) {
    if (t.B.degree() >= m) {
      return "the delayed term has degree " + std::to_string(t.B.degree()) +
             " >= the number of gains " + std::to_string(m) +
             ": the gains cannot make it an arbitrary polynomial";
    }
  }
  if (ch.P0.degree() < m) return "the delayed term's degree reaches P0's (not retarded)";
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(coefficientMatrix(basisOf(ch)));
  if (lu.rank() < m)
    return "the gains do not span every polynomial of degree < " + std::to_string(m);
  return {};
}

std::vector<std::complex<double>> multiplicityConditionRoots(const Polynomial& H, double h, int m) {
  return conditionPolynomial(H, h, m).roots();
}

std::vector<double> maximalMultiplicityRoots(const Polynomial& H, double h, int m) {
  return conditionPolynomial(H, h, m).realRoots();
}

std::optional<std::vector<double>> placeMultipleRoot(const Polynomial& H, double h,
                                                     const std::vector<Polynomial>& basis,
                                                     double s) {
  const int m = static_cast<int>(basis.size());
  if (m == 0 || !std::isfinite(s)) return std::nullopt;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(coefficientMatrix(basis));
  if (lu.rank() < m) return std::nullopt;
  for (const auto& b : basis) {
    if (b.degree() >= m) return std::nullopt;
  }
  // Taylor coefficients g^(k)(s), k < m, then c(lambda) = -sum g_k (lambda - s)^k / k!.
  std::vector<Polynomial> dH(m);
  for (int i = 0; i < m; ++i) dH[i] = H.derivative(i);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m);
  for (int k = 0; k < m; ++k) {
    double gk = 0.0;
    for (int i = 0; i <= k; ++i) gk += binomial(k, i) * std::pow(h, k - i) * dH[i](s);
    gk *= std::exp(s * h);
    // (lambda - s)^k = sum_j C(k, j) lambda^j (-s)^(k-j)
    for (int j = 0; j <= k; ++j) c[j] -= gk / factorial(k) * binomial(k, j) * std::pow(-s, k - j);
  }
  const Eigen::VectorXd x = lu.solve(c);
  return std::vector<double>(x.data(), x.data() + m);
}

std::optional<MultipleRootDesign> maximalMultiplicityDesign(const Characteristic& ch,
                                                            const LoopDelay& d) {
  if (!multipleRootObstacle(ch).empty()) return std::nullopt;
  if (d.kernel.kind == DelayKernel::Kind::Gamma ? !(d.tau > 0.0) : !(d.discreteDelay() > 0.0)) {
    return std::nullopt;
  }
  Polynomial H;
  double h = 0.0;
  plantSide(ch, d, &H, &h);
  const int m = static_cast<int>(ch.terms.size());
  const std::vector<double> s_roots = maximalMultiplicityRoots(H, h, m);
  if (s_roots.empty()) return std::nullopt;
  auto design = multipleRootDesignAt(ch, d, s_roots.back());
  if (design) design->multiplicity = m + 1;
  return design;
}

std::optional<MultipleRootDesign> maximalMultiplicityDesign(const Characteristic& ch, double tau) {
  if (!(tau > 0.0)) return std::nullopt;
  return maximalMultiplicityDesign(ch, LoopDelay{DelayKernel{}, tau, 0.0});
}

std::optional<MultipleRootDesign> multipleRootDesignAt(const Characteristic& ch, const LoopDelay& d,
                                                       double s) {
  if (!multipleRootObstacle(ch).empty() || !(d.tau >= 0.0) || !(d.dead_time >= 0.0))
    return std::nullopt;
  Polynomial H;
  double h = 0.0;
  plantSide(ch, d, &H, &h);
  const auto x = placeMultipleRoot(H, h, basisOf(ch), s);
  if (!x) return std::nullopt;
  MultipleRootDesign design;
  design.s = s;
  design.multiplicity = static_cast<int>(ch.terms.size());
  design.gains = gainsFrom(ch, *x);
  return design;
}

std::optional<MultipleRootDesign> multipleRootDesignAt(const Characteristic& ch, double tau,
                                                       double s) {
  return multipleRootDesignAt(ch, LoopDelay{DelayKernel{}, tau, 0.0}, s);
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
