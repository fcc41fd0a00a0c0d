#include "sim/stick_cart.h"

#include <array>
#include <cmath>

namespace balance::sim {

namespace {
constexpr std::array<CoordinateInfo, 2> kCoords{{
    {"x", "m", "base position"},
    {"phi", "rad", "stick angle from vertical, positive leaning towards +x"},
}};
}  // namespace

std::span<const CoordinateInfo> StickCart::coordinates() const {
  return kCoords;
}

DofMat StickCart::massMatrix(const DofVec& q) const {
  DofMat M(2, 2);
  M(0, 0) = p_.m;
  M(0, 1) = M(1, 0) = 0.5 * p_.m * p_.l * std::cos(q[1]);
  M(1, 1) = p_.m * p_.l * p_.l / 3.0;
  return M;
}

void StickCart::massMatrixDerivatives(const DofVec& q, DofMat* dM) const {
  dM[0] = DofMat::Zero(2, 2);
  dM[1] = DofMat::Zero(2, 2);
  dM[1](0, 1) = dM[1](1, 0) = -0.5 * p_.m * p_.l * std::sin(q[1]);
}

double StickCart::potential(const DofVec& q) const {
  return 0.5 * p_.m * p_.g * p_.l * std::cos(q[1]);
}

DofVec StickCart::potentialGradient(const DofVec& q) const {
  DofVec g(2);
  g[0] = 0.0;
  g[1] = -0.5 * p_.m * p_.g * p_.l * std::sin(q[1]);
  return g;
}

DofVec StickCart::effortDirection() const {
  DofVec b(2);
  b << 1.0, 0.0;  // paper 001 eq. 2.1: (Q, 0)
  return b;
}

// Paper 001 eq. 2.1.
LinearPlant StickCart::linearization() const {
  const double m = p_.m, l = p_.l, g = p_.g;
  LinearPlant lin;
  lin.M0.resize(2, 2);
  lin.M0 << m, 0.5 * m * l, 0.5 * m * l, m * l * l / 3.0;
  lin.S0 = DofMat::Zero(2, 2);
  lin.S0(1, 1) = -0.5 * m * g * l;
  lin.b = effortDirection();
  return lin;
}

const char* StickCart::failure(const State& s) const {
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(s[i])) return "state is not finite";
  }
  if (std::abs(s[1]) > p_.phi_max) return "stick fell";
  if (std::abs(s[0]) > p_.x_max) return "base left the track";
  return nullptr;
}

std::span<const ParamField<StickCart::Params>> StickCart::paramFields() {
  using P = Params;
  static constexpr std::array<ParamField<P>, 5> kFields{{
      {"m", &P::m, "kg", "stick mass (paper 001)"},
      {"l", &P::l, "m", "stick length (paper 001)"},
      {"g", &P::g, "m/s^2", "gravitational acceleration"},
      {"phi_max", &P::phi_max, "rad", "failure when |phi| exceeds it"},
      {"x_max", &P::x_max, "m", "failure when |x| exceeds it (default 1e9: no track limit)"},
  }};
  return kFields;
}

std::vector<ParamInfo> StickCart::params() const {
  return paramInfos(paramFields(), p_);
}

}  // namespace balance::sim
