#pragma once
// The noise model of subject identification (sim/analysis/identify.h): an autoregressive
// process on the controller's residual,
//   v_k = sum_{i=1..p} a_i v_{k-i} + w_k,   w white with variance sigma_w^2,
// fitted by least squares over a fixed window (the covariance method: the exact minimizer of
// sum w_k^2 over that window, the same sum the gains and the delay minimize, so alternating
// the two fits descends one criterion), the order p chosen by the Bayesian information
// criterion BIC(p) = L ln(sigma_p^2) + p ln(L) (Schwarz 1978). A(q) = 1 - sum a_i q^-i is the
// whitening filter: A(q) v = w.

#include <Eigen/Core>

namespace balance::sim {

struct ArNoise {
  Eigen::VectorXd a;            // a_1 .. a_p (empty: white noise)
  double innovation_var = 0.0;  // sigma_w^2 (residual units^2)
  int order() const { return static_cast<int>(a.size()); }
};

// Every order 0..p_max fitted to x over k in [k0, k1) (k0 >= p_max), the least BIC kept.
ArNoise fitArNoise(const Eigen::VectorXd& x, long k0, long k1, int p_max);
// One order p, no selection.
ArNoise fitArNoiseOrder(const Eigen::VectorXd& x, long k0, long k1, int p);

// Column-wise A(q) x: out_k = x_k - sum a_i x_{k-i} for k >= p; rows k < p are left as x_k
// (a fit must start at k0 >= p).
Eigen::MatrixXd whiten(const ArNoise& m, const Eigen::MatrixXd& x);
Eigen::VectorXd whiten(const ArNoise& m, const Eigen::VectorXd& x);

// True when every root of z^p - a_1 z^(p-1) - ... - a_p lies inside the unit circle.
bool isStationary(const ArNoise& m);
// Stationary variance of v (from the impulse response; infinity when not stationary).
double stationaryVariance(const ArNoise& m);

}  // namespace balance::sim
