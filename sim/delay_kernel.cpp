#include "sim/delay_kernel.h"

#include <cmath>

namespace balance::sim {

std::complex<double> kernelTransform(const DelayKernel& k, double tau,
                                     std::complex<double> lambda) {
  if (k.kind == DelayKernel::Kind::Discrete) return std::exp(-lambda * tau);
  const double n = k.n;
  return std::pow(1.0 + lambda * (tau / n), -(n + 1.0));
}

double kernelMean(const DelayKernel& k, double tau) {
  return k.kind == DelayKernel::Kind::Discrete ? tau : (k.n + 1.0) * tau / k.n;
}

}  // namespace balance::sim
