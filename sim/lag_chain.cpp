#include "sim/lag_chain.h"

#include <algorithm>
#include <cmath>

namespace balance::sim {

double poissonTail(int k, double a) {
  if (k <= 0) return 1.0;
  // Log-space start avoids underflow of e^-a a^k / k! for large a.
  double log_term = -a + k * std::log(a) - std::lgamma(k + 1.0);
  double term = std::exp(log_term);
  double sum = 0.0;
  for (int i = k; i < k + 100000; ++i) {
    sum += term;
    term *= a / (i + 1);
    if (i > a && term < 1e-18 * sum) break;
  }
  return std::min(sum, 1.0);
}

LagChain::LagChain(int n, double tau, double dt, int width)
    : stages_(n + 1),
      width_(width),
      z_(static_cast<std::size_t>(stages_) * width, 0.0),
      phi_(stages_),
      gamma0_(stages_),
      gamma1_(stages_) {
  const double a = dt / (tau / n);
  double term = std::exp(-a);
  for (int j = 0; j < stages_; ++j) {
    if (j > 0) term *= a / j;
    phi_[j] = term;
    gamma0_[j] = poissonTail(j + 1, a);
    gamma1_[j] = gamma0_[j] - (j + 1) / a * poissonTail(j + 2, a);
  }
}

void LagChain::reset(const State& value) {
  for (int s = 0; s < stages_; ++s) {
    for (int c = 0; c < width_; ++c) z_[s * width_ + c] = value[c];
  }
}

void LagChain::step(const State& u0, const State& u1) {
  // Last stage first, so each stage still reads the old values of the stages before it.
  for (int j = stages_ - 1; j >= 0; --j) {
    for (int c = 0; c < width_; ++c) {
      double z = gamma0_[j] * u0[c] + gamma1_[j] * (u1[c] - u0[c]);
      for (int i = 0; i <= j; ++i) z += phi_[j - i] * z_[i * width_ + c];
      z_[j * width_ + c] = z;
    }
  }
}

State LagChain::output() const {
  State y(width_);
  for (int c = 0; c < width_; ++c) y[c] = z_[(stages_ - 1) * width_ + c];
  return y;
}

}  // namespace balance::sim
