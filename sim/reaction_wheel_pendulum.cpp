#include "sim/reaction_wheel_pendulum.h"

#include <array>
#include <cmath>

namespace balance::sim {

namespace {
constexpr std::array<CoordinateInfo, 2> kCoords{{
    {"phi", "rad", "pendulum angle from vertical"},
    {"psi", "rad", "reaction wheel angle (absolute)"},
}};
}  // namespace

std::span<const CoordinateInfo> ReactionWheelPendulum::coordinates() const {
  return kCoords;
}

DofMat ReactionWheelPendulum::massMatrix(const DofVec& /*q*/) const {
  DofMat M = DofMat::Zero(2, 2);
  M(0, 0) = bodyInertia();
  M(1, 1) = p_.J_d;
  return M;
}

void ReactionWheelPendulum::massMatrixDerivatives(const DofVec& /*q*/, DofMat* dM) const {
  dM[0] = DofMat::Zero(2, 2);
  dM[1] = DofMat::Zero(2, 2);
}

double ReactionWheelPendulum::potential(const DofVec& q) const {
  return p_.g * (p_.L * p_.m + p_.l * p_.m_d) * std::cos(q[0]);
}

DofVec ReactionWheelPendulum::potentialGradient(const DofVec& q) const {
  DofVec g(2);
  g[0] = -p_.g * (p_.L * p_.m + p_.l * p_.m_d) * std::sin(q[0]);
  g[1] = 0.0;
  return g;
}

DofVec ReactionWheelPendulum::effortDirection() const {
  DofVec b(2);
  b << -1.0, 1.0;  // paper 003 eq. 1-2: -Q on the body, +Q on the wheel
  return b;
}

// Paper 003 eq. 1-2: (l^2 m_d + J_A) phiddot - g (L m + l m_d) phi = -Q,  J_d psiddot = Q.
LinearPlant ReactionWheelPendulum::linearization() const {
  LinearPlant lin;
  lin.M0 = DofMat::Zero(2, 2);
  lin.M0(0, 0) = bodyInertia();
  lin.M0(1, 1) = p_.J_d;
  lin.S0 = DofMat::Zero(2, 2);
  lin.S0(0, 0) = -p_.g * (p_.L * p_.m + p_.l * p_.m_d);
  lin.b = effortDirection();
  return lin;
}

const char* ReactionWheelPendulum::failure(const State& s) const {
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(s[i])) return "state is not finite";
  }
  if (std::abs(s[0]) > p_.phi_max) return "pendulum fell";
  return nullptr;
}

std::span<const ParamField<ReactionWheelPendulum::Params>> ReactionWheelPendulum::paramFields() {
  using P = Params;
  static constexpr std::array<ParamField<P>, 8> kFields{{
      {"l", &P::l, "m", "pivot to wheel axle (paper 003)"},
      {"L", &P::L, "m", "pivot to the body's centre of mass (paper 003)"},
      {"J_A", &P::J_A, "kg m^2", "body inertia about the pivot (paper 003)"},
      {"J_d", &P::J_d, "kg m^2", "wheel inertia about its axle (paper 003)"},
      {"m", &P::m, "kg", "body mass (paper 003)"},
      {"m_d", &P::m_d, "kg", "wheel mass (paper 003)"},
      {"g", &P::g, "m/s^2", "gravitational acceleration"},
      {"phi_max", &P::phi_max, "rad", "failure when |phi| exceeds it (paper 003: 20 deg)"},
  }};
  return kFields;
}

std::vector<ParamInfo> ReactionWheelPendulum::params() const {
  return paramInfos(paramFields(), p_);
}

}  // namespace balance::sim
