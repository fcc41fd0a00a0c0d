#include "sim/analysis/ar_noise.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/analysis/eigenvalues.h"

namespace balance::sim {

namespace {

// R(i, j) = sum_{k=k0}^{k1-1} x_{k-i} x_{k-j}, i, j = 0..p: the first row by dot products,
// the rest by the shift recursion R(i+1, j+1) = R(i, j) + x_{k0-1-i} x_{k0-1-j}
// - x_{k1-1-i} x_{k1-1-j}.
Eigen::MatrixXd laggedProducts(const Eigen::VectorXd& x, long k0, long k1, int p) {
  const long L = k1 - k0;
  Eigen::MatrixXd R(p + 1, p + 1);
  for (int j = 0; j <= p; ++j) R(0, j) = x.segment(k0, L).dot(x.segment(k0 - j, L));
  for (int i = 0; i < p; ++i) {
    for (int j = i; j < p; ++j) {
      R(i + 1, j + 1) = R(i, j) + x[k0 - 1 - i] * x[k0 - 1 - j] - x[k1 - 1 - i] * x[k1 - 1 - j];
    }
  }
  for (int i = 0; i <= p; ++i) {
    for (int j = 0; j < i; ++j) R(i, j) = R(j, i);
  }
  return R;
}

ArNoise solveOrder(const Eigen::MatrixXd& R, int p, long L) {
  ArNoise m;
  if (p == 0) {
    m.innovation_var = R(0, 0) / static_cast<double>(L);
    return m;
  }
  const Eigen::MatrixXd A = R.block(1, 1, p, p);
  const Eigen::VectorXd b = R.block(1, 0, p, 1);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
    m.innovation_var = std::numeric_limits<double>::infinity();
    return m;
  }
  m.a = ldlt.solve(b);
  m.innovation_var = std::max(0.0, R(0, 0) - m.a.dot(b)) / static_cast<double>(L);
  return m;
}

}  // namespace

ArNoise fitArNoiseOrder(const Eigen::VectorXd& x, long k0, long k1, int p) {
  return solveOrder(laggedProducts(x, k0, k1, p), p, k1 - k0);
}

ArNoise fitArNoise(const Eigen::VectorXd& x, long k0, long k1, int p_max) {
  const Eigen::MatrixXd R = laggedProducts(x, k0, k1, p_max);
  const long L = k1 - k0;
  ArNoise best;
  double best_bic = std::numeric_limits<double>::infinity();
  for (int p = 0; p <= p_max; ++p) {
    ArNoise m = solveOrder(R, p, L);
    if (!(m.innovation_var > 0.0) || !std::isfinite(m.innovation_var)) continue;
    const double bic = L * std::log(m.innovation_var) + p * std::log(static_cast<double>(L));
    if (bic < best_bic) {
      best_bic = bic;
      best = m;
    }
  }
  if (!std::isfinite(best_bic)) best = solveOrder(R, 0, L);
  return best;
}

Eigen::MatrixXd whiten(const ArNoise& m, const Eigen::MatrixXd& x) {
  const int p = m.order();
  Eigen::MatrixXd out = x;
  const long n = x.rows();
  if (p == 0 || n <= p) return out;
  for (int i = 1; i <= p; ++i) {
    out.bottomRows(n - p) -= m.a[i - 1] * x.middleRows(p - i, n - p);
  }
  return out;
}

Eigen::VectorXd whiten(const ArNoise& m, const Eigen::VectorXd& x) {
  // The one-column matrix: the same filter, element for element.
  return whiten(m, Eigen::MatrixXd(x)).col(0);
}

bool isStationary(const ArNoise& m) {
  const int p = m.order();
  if (p == 0) return true;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(p, p);  // companion matrix
  C.row(0) = m.a.transpose();
  for (int i = 1; i < p; ++i) C(i, i - 1) = 1.0;
  const Eigen::VectorXcd z = eigenvalues(C);
  return z.cwiseAbs().maxCoeff() < 1.0 - 1e-9;
}

double stationaryVariance(const ArNoise& m) {
  if (!isStationary(m)) return std::numeric_limits<double>::infinity();
  // sum of the squared impulse response h: h_0 = 1, h_k = sum a_i h_{k-i}.
  const int p = m.order();
  std::vector<double> h{1.0};
  double sum = 1.0;
  for (long k = 1; k < 10000000; ++k) {
    double v = 0.0;
    for (int i = 1; i <= p && i <= k; ++i) v += m.a[i - 1] * h[k - i];
    h.push_back(v);
    sum += v * v;
    if (k > 10 * p && std::abs(v) < 1e-12 && std::abs(h[k - 1]) < 1e-12) break;
  }
  return sum * m.innovation_var;
}

}  // namespace balance::sim
