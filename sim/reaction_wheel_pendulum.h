#pragma once
// The reaction-wheel pendulum of paper 003 (Lublovary & Insperger).
//
// Coordinates q = (phi, psi): phi is the pendulum's angle from vertical (rad), psi the
// wheel's absolute angle (rad). The pendulum body (mass m, centre at L, inertia J_A about
// the pivot A) carries at distance l a wheel of mass m_d and inertia J_d about its axle. The
// motor's torque Q acts on the wheel and, reacting, -Q on the body:
//   T = 1/2 (J_A + l^2 m_d) phidot^2 + 1/2 J_d psidot^2,   V = g (L m + l m_d) cos(phi).
// Linearized: paper 003 eq. 1 and eq. 2 (eq. 2 as printed lost a dot: J_d psi-double-dot = Q).

#include "sim/param_fields.h"
#include "sim/plant.h"

namespace balance::sim {

class ReactionWheelPendulum final : public Plant {
 public:
  struct Params {
    double l = 0.3;             // m, pivot to wheel axle (paper 003 sec. 2.1)
    double L = 0.2015;          // m, pivot to the body's centre of mass
    double J_A = 0.033;         // kg m^2, body inertia about the pivot A
    double J_d = 0.0044546;     // kg m^2, wheel inertia about its axle
    double m = 0.64;            // kg, body mass
    double m_d = 0.23;          // kg, wheel mass
    double g = 9.81;            // m/s^2
    double phi_max = 0.349066;  // rad, failure beyond 20 deg (paper 003 sec. 4)
  };

  explicit ReactionWheelPendulum(const Params& p) : p_(p) {}

  PlantKind kind() const override { return PlantKind::ReactionWheel; }
  int dof() const override { return 2; }
  std::span<const CoordinateInfo> coordinates() const override;
  DofMat massMatrix(const DofVec& q) const override;
  void massMatrixDerivatives(const DofVec& q, DofMat* dM) const override;
  double potential(const DofVec& q) const override;
  DofVec potentialGradient(const DofVec& q) const override;
  DofVec effortDirection() const override;
  int drivenCoordinate() const override { return -1; }  // torque only
  LinearPlant linearization() const override;
  const char* failure(const State& s) const override;
  std::vector<ParamInfo> params() const override;
  // The parameters' table (sim/param_fields.h): params() and the registry's overrides.
  static std::span<const ParamField<Params>> paramFields();

  const Params& parameters() const { return p_; }
  // l^2 m_d + J_A (kg m^2): the divisor of the scaled gains of paper 003 eq. 6-7.
  double bodyInertia() const { return p_.l * p_.l * p_.m_d + p_.J_A; }
  // alpha^2 = g (L m + l m_d) / (l^2 m_d + J_A) (1/s^2), paper 003 eq. 5 (printed "a").
  double alpha2() const { return p_.g * (p_.L * p_.m + p_.l * p_.m_d) / bodyInertia(); }
  // k = (l^2 m_d + J_A) / J_d (1), paper 003 eq. 5.
  double k() const { return bodyInertia() / p_.J_d; }

 private:
  Params p_;
};

}  // namespace balance::sim
