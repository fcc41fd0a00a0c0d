#pragma once
// Paper 001 eq. 3.9 with its lambda^2 coefficient corrected (derived in
// tests/sim/characteristic_test.cpp): the stick under delayed PD control with the gamma
// kernel n = 2 (mode t), as a monic degree-5 polynomial, coefficients from lambda^0 up.
// Used by the characteristic and quasi-polynomial tests.

#include <array>

namespace balance::sim {

inline std::array<double, 6> stickGammaTwoCoefficients(double m, double l, double P, double D,
                                                       double t, double g) {
  return {48 / (m * l * t * t * t) * (P - m * g),
          48 / (m * l * t * t * t) * (D - 1.5 * m * g * t),
          8 / (t * t * t) - 36 * g / (l * t),
          12 / (t * t) - 6 * g / l,
          6 / t,
          1.0};
}

}  // namespace balance::sim
