#pragma once
// The number of characteristic roots in the open right half-plane, by the argument
// principle along the imaginary axis (Stepan, Retarded Dynamical Systems, 1989):
// for a retarded characteristic function whose P0 has degree n,
//   N = n/2 - (1/pi) * (change of arg Delta(i omega) as omega goes from 0 to infinity),
// because on a large right half-circle Delta behaves like its leading term lambda^n (the
// delayed part has lower degree and |E| <= 1 there). This is independent of any
// discretization of the delay equation, so it checks the spectral method's verdicts.

#include <optional>

#include "sim/analysis/characteristic.h"
#include "sim/delay_kernel.h"

namespace balance::sim {

struct RootCount {
  int unstable = 0;      // roots with Re > 0 (of the reduced characteristic function)
  bool on_axis = false;  // a root sits on the imaginary axis (to the sampling tolerance)
};

// nullopt if the function is not retarded for these gains (neutral/advanced).
std::optional<RootCount> countUnstableRoots(const Characteristic& ch, const Gains& g,
                                            const DelayKernel& kernel, double tau);

}  // namespace balance::sim
