#pragma once
// The gamma kernel of paper 001 eq. 2.3 realized as n+1 identical first-order lags of time
// constant T = tau/n (sim/delay_kernel.h), stepped EXACTLY for an input that is linear over
// each step:
//   z' = (1/T)(-z + N z + e_0 u)   (N the shift: stage j is driven by stage j-1),
// so with a = dt/T the transition e^(A dt) is lower-triangular Toeplitz with column
// phi_j = e^-a a^j / j!, the response to the input at the step's start is
// gamma0_j = P(j+1, a), and the response to its ramp (u1 - u0) s/dt is
// gamma1_j = P(j+1, a) - (j+1)/a P(j+2, a), P(k, a) the Poisson tail (regularized lower
// incomplete gamma function). No stiffness limit: any n, any dt.

#include <vector>

#include "sim/types.h"

namespace balance::sim {

class LagChain {
 public:
  // n >= 1 (n+1 stages), tau > 0 (the kernel's mode), dt > 0, width = signal size.
  LagChain(int n, double tau, double dt, int width);

  // Every stage at rest at `value` (the history before t = 0 is constant).
  void reset(const State& value);
  // Advance one step; the input goes linearly from u0 (at t_k) to u1 (at t_{k+1}).
  void step(const State& u0, const State& u1);
  // The kernel's output: the last stage.
  State output() const;

  int stages() const { return stages_; }

 private:
  int stages_;
  int width_;
  std::vector<double> z_;  // stages x width
  std::vector<double> phi_, gamma0_, gamma1_;
};

// P(k, a) = e^-a sum_{i >= k} a^i / i! (no cancellation for small a).
double poissonTail(int k, double a);

}  // namespace balance::sim
