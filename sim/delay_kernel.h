#pragma once
// How a delayed PD law weighs the past (paper 001 eq. 2.2-2.3).
//
// Discrete: the state at t - tau.
// Gamma (paper 001 eq. 2.3): w_n(theta) = (-1)^n n^(n+1) / (tau^(n+1) n!) theta^n e^(n theta/tau)
// on theta <= 0, a gamma density of shape n+1 and rate n/tau. Its maximum is at -tau (so tau
// is the MODE of the delay, not its mean, which is (n+1) tau / n), and its Laplace transform
// is (1 + lambda tau/n)^-(n+1): exactly a chain of n+1 identical first-order lags of time
// constant tau/n, which is how the simulator realizes it (no convolution). n -> infinity
// gives back the discrete delay (eq. 2.4).

#include <complex>

namespace balance::sim {

struct DelayKernel {
  enum class Kind { Discrete, Gamma };
  Kind kind = Kind::Discrete;
  int n = 2;  // gamma kernel order (>= 1); ignored for Discrete
};

// Laplace transform of the kernel: integral of w(theta) e^(lambda theta) over theta <= 0.
std::complex<double> kernelTransform(const DelayKernel& k, double tau, std::complex<double> lambda);

// Mean delay (s): tau for the discrete kernel, (n+1) tau / n for the gamma kernel.
double kernelMean(const DelayKernel& k, double tau);

}  // namespace balance::sim
