#pragma once
// D-curves (D-subdivision, Neimark): the curves in the plane of two gains where a
// characteristic root lies on the imaginary axis, the others fixed (paper 000 eq. 4-5, 9-10,
// 14-15, 19-21; paper 003 eq. 13-14). The number of unstable roots changes only across them.
//
// Delta(i omega) = P0 + E (c_rest + x B_x + y B_y) = 0 is linear in the two gains x, y:
//   omega > 0: two real equations, [Re(E B_x) Re(E B_y); Im(E B_x) Im(E B_y)] (x, y) =
//              -(Re, Im)(P0 + E c_rest), solved for each omega (skipped where singular);
//   omega = 0: one real equation, a straight line (root lambda = 0).
// The frequencies worth sampling are bounded: a crossing with |gains| inside the window
// needs |P0(i omega)| <= |E| |c(i omega)| <= sum |gain| |B_g(i omega)| (|E| <= 1 on the
// axis), which fails beyond a radius computed from the coefficients.

#include <vector>

#include "sim/analysis/characteristic.h"
#include "sim/analysis/gain_axis.h"
#include "sim/analysis/quasi_polynomial.h"

namespace balance::sim {

struct Window {
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;  // axis units
};

struct DCurvePoint {
  double omega = 0.0;       // rad/s
  double x = 0.0, y = 0.0;  // axis units
};

struct DCurve {
  bool zero_frequency = false;      // the omega = 0 line
  std::vector<DCurvePoint> points;  // one connected branch, omega ascending
};

struct DCurveSpec {
  Characteristic ch;  // reduced to the active gains
  Gains fixed;        // the other gains (physical units); the axes' entries are ignored
  GainAxis x, y;
  LoopDelay delay;
  Window window;           // points are kept within the window widened by half its size
  double omega_max = 0.0;  // rad/s; 0 = the bound above
  int samples = 4000;      // initial uniform samples in (0, omega_max], refined where needed
};

std::vector<DCurve> dCurves(const DCurveSpec& s);

// The frequency bound above (rad/s).
double crossingFrequencyBound(const DCurveSpec& s);

}  // namespace balance::sim
