#pragma once
// Sampled-data (digital) control: the discrete map over one sampling period (paper 003
// eq. 15-18), built generically from the state-space form (sim/analysis/state_space.h).
//
// The manipulated variable computed at the sampling instant t_i = i T from the state d
// periods earlier is held over [t_i, t_{i+1}) (zero-order hold; delay = d whole periods):
//   v_i = K x_{i-d},   x_{i+1} = Phi x_i + Gamma v_i + Phi J (v_i - v_{i-1}),
//   Phi = e^(A T),  Gamma = int_0^T e^(A s) ds B   (eq. 17; one matrix exponential of the
//   augmented matrix [[A, B], [0, 0]] T gives both).
// The map's state is z_i = (x_i, v_i, ..., v_{i+d-1}) (the inputs already decided), plus
// v_{i-1} if a held input's jump moves the state (J != 0). For paper 003 (torque, d = 1) this
// is G = [[Phi, Gamma], [K, 0]], eq. 16, with their u_{i-1} = -v_i / (l^2 m_d + J_A).
// The loop is asymptotically stable iff every eigenvalue of G (multiplier) is inside the
// unit circle.

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "sim/analysis/polynomial.h"
#include "sim/analysis/state_space.h"

namespace balance::sim {

struct SampledMap {
  Eigen::MatrixXd G;
  Eigen::MatrixXd Phi;
  Eigen::VectorXd Gamma;
  int plant_size = 0;            // x's size (the first components of z)
  int delay_steps = 0;           // d
  bool tracks_previous = false;  // z ends with v_{i-1}
};

// period T > 0 (s), delay_steps d >= 0.
SampledMap sampledMap(const StateSpace& ss, const Eigen::RowVectorXd& K, double period,
                      int delay_steps);

struct Multipliers {
  std::vector<std::complex<double>> z;  // eigenvalues of G, largest modulus first
  double radius = 0.0;                  // spectral radius
};

Multipliers multipliers(const Eigen::MatrixXd& G);

// det(z I - G) from the eigenvalues (small G).
Polynomial characteristicPolynomial(const Eigen::MatrixXd& G);

}  // namespace balance::sim
