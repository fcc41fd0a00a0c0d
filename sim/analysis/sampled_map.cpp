#include "sim/analysis/sampled_map.h"

#include <Eigen/Core>
#include <algorithm>
#include <unsupported/Eigen/MatrixFunctions>

#include "sim/analysis/eigenvalues.h"

namespace balance::sim {

SampledMap sampledMap(const StateSpace& ss, const Eigen::RowVectorXd& K, double T, int d) {
  const int n = ss.size();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
  aug.topLeftCorner(n, n) = ss.A * T;
  aug.topRightCorner(n, 1) = ss.B * T;
  const Eigen::MatrixXd E = aug.exp();
  SampledMap m;
  m.Phi = E.topLeftCorner(n, n);
  m.Gamma = E.topRightCorner(n, 1);
  m.plant_size = n;
  m.delay_steps = d;
  m.tracks_previous = ss.jumps();
  const Eigen::VectorXd PJ =
      m.tracks_previous ? Eigen::VectorXd(m.Phi * ss.J) : Eigen::VectorXd::Zero(n);
  const int size = n + d + (m.tracks_previous ? 1 : 0);
  const int prev = n + d;  // index of v_{i-1} when tracked
  m.G = Eigen::MatrixXd::Zero(size, size);
  if (d == 0) {
    // v_i = K x_i.
    m.G.topLeftCorner(n, n) = m.Phi + (m.Gamma + PJ) * K;
    if (m.tracks_previous) {
      m.G.block(0, prev, n, 1) = -PJ;
      m.G.block(prev, 0, 1, n) = K;
    }
    return m;
  }
  // z = (x_i, v_i, ..., v_{i+d-1} [, v_{i-1}]).
  m.G.topLeftCorner(n, n) = m.Phi;
  m.G.block(0, n, n, 1) = m.Gamma + PJ;
  if (m.tracks_previous) {
    m.G.block(0, prev, n, 1) = -PJ;
    m.G(prev, n) = 1.0;  // next v_{i-1} is v_i
  }
  for (int j = 1; j < d; ++j) m.G(n + j - 1, n + j) = 1.0;  // the queue moves up
  m.G.block(n + d - 1, 0, 1, n) = K;                        // v_{i+d} = K x_i
  return m;
}

Multipliers multipliers(const Eigen::MatrixXd& G) {
  Multipliers out;
  if (G.rows() == 0) return out;
  const Eigen::VectorXcd ev = eigenvalues(G);
  for (int i = 0; i < ev.size(); ++i) out.z.push_back(ev[i]);
  std::sort(out.z.begin(), out.z.end(), [](const auto& a, const auto& b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    return a.imag() > b.imag();
  });
  out.radius = std::abs(out.z.front());
  return out;
}

Polynomial characteristicPolynomial(const Eigen::MatrixXd& G) {
  const Multipliers m = multipliers(G);
  std::vector<std::complex<double>> c{1.0};
  for (const auto& z : m.z) {
    std::vector<std::complex<double>> next(c.size() + 1, 0.0);
    for (std::size_t k = 0; k < c.size(); ++k) {
      next[k + 1] += c[k];
      next[k] -= z * c[k];
    }
    c = next;
  }
  std::vector<double> re(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) re[k] = c[k].real();
  return Polynomial(std::move(re));
}

}  // namespace balance::sim
