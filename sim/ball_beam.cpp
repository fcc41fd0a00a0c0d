#include "sim/ball_beam.h"

#include <array>
#include <cmath>

namespace balance::sim {

namespace {
constexpr std::array<CoordinateInfo, 2> kCoords{{
    {"x", "m", "ball position along the beam from the pivot"},
    {"psi", "rad", "see-saw angle from horizontal, counterclockwise"},
}};
}  // namespace

BallBeam::BallBeam(const Params& p) : p_(p), theta1_(p.m1 * p.l1 * p.l1 / 12.0) {}

std::span<const CoordinateInfo> BallBeam::coordinates() const {
  return kCoords;
}

DofMat BallBeam::massMatrix(const DofVec& q) const {
  DofMat M = DofMat::Zero(2, 2);
  M(0, 0) = p_.m2 * (1.0 + p_.rolling);
  M(1, 1) = theta1_ + p_.m2 * q[0] * q[0];
  return M;
}

void BallBeam::massMatrixDerivatives(const DofVec& q, DofMat* dM) const {
  dM[0] = DofMat::Zero(2, 2);
  dM[0](1, 1) = 2.0 * p_.m2 * q[0];  // d(theta1 + m2 x^2)/dx
  dM[1] = DofMat::Zero(2, 2);
}

double BallBeam::potential(const DofVec& q) const {
  return p_.m2 * p_.g * q[0] * std::sin(q[1]);
}

DofVec BallBeam::potentialGradient(const DofVec& q) const {
  DofVec g(2);
  g[0] = p_.m2 * p_.g * std::sin(q[1]);
  g[1] = p_.m2 * p_.g * q[0] * std::cos(q[1]);
  return g;
}

DofVec BallBeam::effortDirection() const {
  DofVec b(2);
  b << 0.0, -1.0;  // paper 000 eq. 16: (0, -Q)
  return b;
}

// Paper 000 eq. 16 (with rolling = 0):
//   diag(m2 (1 + rolling), theta1) qddot + [[0, m2 g], [m2 g, 0]] q = (0, -Q).
LinearPlant BallBeam::linearization() const {
  LinearPlant lin;
  lin.M0 = DofMat::Zero(2, 2);
  lin.M0(0, 0) = p_.m2 * (1.0 + p_.rolling);
  lin.M0(1, 1) = theta1_;
  lin.S0 = DofMat::Zero(2, 2);
  lin.S0(0, 1) = p_.m2 * p_.g;
  lin.S0(1, 0) = p_.m2 * p_.g;
  lin.b = effortDirection();
  return lin;
}

const char* BallBeam::failure(const State& s) const {
  if (!std::isfinite(s[0]) || !std::isfinite(s[1])) return "state is not finite";
  if (std::abs(s[0]) > p_.x_max) return "ball left the beam";
  if (std::abs(s[1]) > p_.psi_max) return "see-saw hit its stop";
  return nullptr;
}

std::span<const ParamField<BallBeam::Params>> BallBeam::paramFields() {
  using P = Params;
  static constexpr std::array<ParamField<P>, 7> kFields{{
      {"m1", &P::m1, "kg", "see-saw mass (paper 000 sec. 3.4)"},
      {"l1", &P::l1, "m", "see-saw length, pivot at its centre (paper 000 sec. 3.4)"},
      {"m2", &P::m2, "kg", "ball mass (paper 000 sec. 3.4)"},
      {"rolling", &P::rolling, "1",
       "ball inertia J/(m2 r^2): 0 point mass (paper), 0.4 solid sphere", false},
      {"g", &P::g, "m/s^2", "gravitational acceleration"},
      {"x_max", &P::x_max, "m",
       "failure when |x| exceeds it (default l1/2: the ball leaves the beam)"},
      {"psi_max", &P::psi_max, "rad", "see-saw stop: failure when |psi| exceeds it"},
  }};
  return kFields;
}

std::vector<ParamInfo> BallBeam::params() const {
  return paramInfos(paramFields(), p_);
}

}  // namespace balance::sim
