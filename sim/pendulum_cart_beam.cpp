#include "sim/pendulum_cart_beam.h"

#include <array>
#include <cmath>

namespace balance::sim {

namespace {
constexpr std::array<CoordinateInfo, 3> kCoords{{
    {"x", "m", "cart position along the beam from the pivot"},
    {"psi", "rad", "see-saw angle from horizontal, counterclockwise"},
    {"phi", "rad", "pendulum angle from the beam's normal (relative), counterclockwise"},
}};
}  // namespace

namespace {

// M(q) (its derivation: sim/pendulum_cart_beam.h), from the total cart mass Mt = m2 + m3, c = m3 l3
// / 2, the stick's J3 = m3 l3^2 / 3 about its foot, the beam's theta1 and the configuration's x,
// cos phi, sin phi.
void fillMass(DofMat& M, double Mt, double c, double J3, double theta1, double x, double cphi,
              double sphi) {
  M(0, 0) = Mt;
  M(0, 1) = M(1, 0) = -c * cphi;
  M(0, 2) = M(2, 0) = -c * cphi;
  M(1, 1) = Mt * x * x + theta1 + J3 - 2.0 * c * x * sphi;
  M(1, 2) = M(2, 1) = J3 - c * x * sphi;
  M(2, 2) = J3;
}

}  // namespace

PendulumCartBeam::PendulumCartBeam(const Params& p) : p_(p), theta1_(p.m1 * p.l1 * p.l1 / 12.0) {}

std::span<const CoordinateInfo> PendulumCartBeam::coordinates() const {
  return kCoords;
}

DofMat PendulumCartBeam::massMatrix(const DofVec& q) const {
  const double x = q[0], phi = q[2];
  const double Mt = p_.m2 + p_.m3, c = 0.5 * p_.m3 * p_.l3, J3 = p_.m3 * p_.l3 * p_.l3 / 3.0;
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  DofMat M(3, 3);
  fillMass(M, Mt, c, J3, theta1_, x, cphi, sphi);
  return M;
}

void PendulumCartBeam::massMatrixDerivatives(const DofVec& q, DofMat* dM) const {
  const double x = q[0], phi = q[2];
  const double Mt = p_.m2 + p_.m3, c = 0.5 * p_.m3 * p_.l3;
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  // d/dx
  dM[0] = DofMat::Zero(3, 3);
  dM[0](1, 1) = 2.0 * Mt * x - 2.0 * c * sphi;
  dM[0](1, 2) = dM[0](2, 1) = -c * sphi;
  // d/dpsi: M does not depend on psi
  dM[1] = DofMat::Zero(3, 3);
  // d/dphi
  dM[2] = DofMat::Zero(3, 3);
  dM[2](0, 1) = dM[2](1, 0) = c * sphi;
  dM[2](0, 2) = dM[2](2, 0) = c * sphi;
  dM[2](1, 1) = -2.0 * c * x * cphi;
  dM[2](1, 2) = dM[2](2, 1) = -c * x * cphi;
}

double PendulumCartBeam::potential(const DofVec& q) const {
  const double Mt = p_.m2 + p_.m3, c = 0.5 * p_.m3 * p_.l3;
  return Mt * p_.g * q[0] * std::sin(q[1]) + c * p_.g * std::cos(q[1] + q[2]);
}

DofVec PendulumCartBeam::potentialGradient(const DofVec& q) const {
  const double Mt = p_.m2 + p_.m3, c = 0.5 * p_.m3 * p_.l3;
  const double s_tilt = std::sin(q[1] + q[2]);
  DofVec g(3);
  g[0] = Mt * p_.g * std::sin(q[1]);
  g[1] = Mt * p_.g * q[0] * std::cos(q[1]) - c * p_.g * s_tilt;
  g[2] = -c * p_.g * s_tilt;
  return g;
}

// The same M, h and dV/dq as massMatrix, massMatrixDerivatives and potentialGradient, with
// each sine and cosine computed once (this is the simulator's hot path).
void PendulumCartBeam::dynamics(const DofVec& q, const DofVec& qd, DofMat& M, DofVec& F) const {
  const double x = q[0];
  const double Mt = p_.m2 + p_.m3, c = 0.5 * p_.m3 * p_.l3, J3 = p_.m3 * p_.l3 * p_.l3 / 3.0;
  const double cphi = std::cos(q[2]), sphi = std::sin(q[2]);
  const double cpsi = std::cos(q[1]), spsi = std::sin(q[1]);
  const double s_tilt = spsi * cphi + cpsi * sphi;  // sin(psi + phi)
  M.resize(3, 3);
  fillMass(M, Mt, c, J3, theta1_, x, cphi, sphi);
  // h from the nonzero entries of dM/dx and dM/dphi (sim/lagrangian.h), expanded:
  //   dM/dx:   (1,1) = 2 Mt x - 2 c sphi, (1,2) = (2,1) = -c sphi
  //   dM/dphi: (0,1) = (0,2) = c sphi (and symmetric), (1,1) = -2 c x cphi, (1,2) = -c x cphi
  const double xd = qd[0], psid = qd[1], phid = qd[2];
  const double ax11 = 2.0 * Mt * x - 2.0 * c * sphi, ax12 = -c * sphi;
  const double ap01 = c * sphi, ap11 = -2.0 * c * x * cphi, ap12 = -c * x * cphi;
  // v_x = dM/dx qd, v_phi = dM/dphi qd
  const double vx1 = ax11 * psid + ax12 * phid, vx2 = ax12 * psid;
  const double vp0 = ap01 * (psid + phid), vp1 = ap01 * xd + ap11 * psid + ap12 * phid,
               vp2 = ap01 * xd + ap12 * psid;
  const double qvx = psid * vx1 + phid * vx2;
  const double qvp = xd * vp0 + psid * vp1 + phid * vp2;
  const double h0 = phid * vp0 - 0.5 * qvx;
  const double h1 = xd * vx1 + phid * vp1;
  const double h2 = xd * vx2 + phid * vp2 - 0.5 * qvp;
  F.resize(3);
  F[0] = -h0 - Mt * p_.g * spsi;
  F[1] = -h1 - (Mt * p_.g * x * cpsi - c * p_.g * s_tilt);
  F[2] = -h2 + c * p_.g * s_tilt;
}

DofVec PendulumCartBeam::effortDirection() const {
  DofVec b(3);
  b << 0.0, -1.0, 0.0;  // paper 000 eq. 31: Q* = (0, -Q, 0)
  return b;
}

// Paper 000 eq. 32 and 33.
LinearPlant PendulumCartBeam::linearization() const {
  const double m1 = p_.m1, m2 = p_.m2, m3 = p_.m3, l1 = p_.l1, l3 = p_.l3, g = p_.g;
  LinearPlant lin;
  lin.M0.resize(3, 3);
  lin.M0 << m2 + m3, -l3 * m3 / 2, -l3 * m3 / 2,                               //
      -l3 * m3 / 2, (l1 * l1 * m1 + 4 * l3 * l3 * m3) / 12, l3 * l3 * m3 / 3,  //
      -l3 * m3 / 2, l3 * l3 * m3 / 3, l3 * l3 * m3 / 3;
  lin.S0.resize(3, 3);
  lin.S0 << 0, g * (m2 + m3), 0,                              //
      g * (m2 + m3), -0.5 * g * l3 * m3, -0.5 * g * l3 * m3,  //
      0, -0.5 * g * l3 * m3, -0.5 * g * l3 * m3;
  lin.b = effortDirection();
  return lin;
}

const char* PendulumCartBeam::failure(const State& s) const {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(s[i])) return "state is not finite";
  }
  if (std::abs(s[1] + s[2]) > p_.phi_max) return "pendulum fell";
  if (std::abs(s[0]) > p_.x_max) return "cart left the beam";
  if (std::abs(s[1]) > p_.psi_max) return "see-saw hit its stop";
  return nullptr;
}

std::span<const ParamField<PendulumCartBeam::Params>> PendulumCartBeam::paramFields() {
  using P = Params;
  static constexpr std::array<ParamField<P>, 9> kFields{{
      {"m1", &P::m1, "kg", "see-saw mass (paper 000)"},
      {"l1", &P::l1, "m", "see-saw length, pivot at its centre (paper 000)"},
      {"m2", &P::m2, "kg", "cart mass (paper 000)"},
      {"m3", &P::m3, "kg", "pendulum (uniform rod) mass (paper 000 sec. 4.1)"},
      {"l3", &P::l3, "m", "pendulum length (paper 000 sec. 4.1)"},
      {"g", &P::g, "m/s^2", "gravitational acceleration"},
      {"x_max", &P::x_max, "m",
       "failure when |x| exceeds it (default l1/2: the cart leaves the beam)"},
      {"psi_max", &P::psi_max, "rad", "see-saw stop: failure when |psi| exceeds it"},
      {"phi_max", &P::phi_max, "rad",
       "failure when the pendulum's tilt from vertical |psi + phi| exceeds it"},
  }};
  return kFields;
}

std::vector<ParamInfo> PendulumCartBeam::params() const {
  return paramInfos(paramFields(), p_);
}

}  // namespace balance::sim
