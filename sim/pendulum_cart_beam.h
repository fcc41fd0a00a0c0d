#pragma once
// Model 2 of paper 000 (Buza & Insperger): a cart carrying an inverted pendulum, rolling on
// a see-saw pivoted at its centre.
//
// Coordinates q = (x, psi, phi): x is the cart's position along the beam (m), psi the beam's
// angle from horizontal (rad, counterclockwise), phi the pendulum's angle from the beam's
// normal (rad, counterclockwise), i.e. RELATIVE to the beam as in paper 000 eq. 31-33. The
// pendulum's tilt from vertical is psi + phi.
//
// Cart: point mass m2 on the beam's line. Pendulum: uniform rod of mass m3 and length l3,
// pinned to the cart; its centre at l3/2. With c = m3 l3/2, J3 = m3 l3^2/3, Mt = m2 + m3:
//   T = 1/2 Mt (xdot^2 + x^2 psidot^2) + 1/2 theta1 psidot^2 + 1/2 J3 (psidot + phidot)^2
//       - c (psidot + phidot)(xdot cos(phi) + x psidot sin(phi)),
//   V = Mt g x sin(psi) + c g cos(psi + phi).
// Linearized at q = 0 this gives exactly paper 000 eq. 32 (M) and eq. 33 (S); the torque Q
// acts as the generalized force -Q on psi (eq. 31). Our derivation agrees with the printed
// signs of both matrices.

#include "sim/param_fields.h"
#include "sim/plant.h"

namespace balance::sim {

class PendulumCartBeam final : public Plant {
 public:
  struct Params {
    double m1 = 2.0;          // kg, see-saw mass (paper 000 sec. 3.4 / 4.1)
    double l1 = 2.0;          // m, see-saw length, pivot at its centre
    double m2 = 1.0;          // kg, cart mass
    double m3 = 0.1;          // kg, pendulum (uniform rod) mass (paper 000 sec. 4.1)
    double l3 = 1.0;          // m, pendulum length (paper 000 sec. 4.1)
    double g = 9.81;          // m/s^2
    double x_max = 1.0;       // m, failure when |x| exceeds it (default l1/2: off the beam)
    double psi_max = 0.5236;  // rad, see-saw mechanical stop (30 deg)
    double phi_max = 0.5236;  // rad, failure when the pendulum's tilt |psi + phi| exceeds it
  };

  explicit PendulumCartBeam(const Params& p);

  PlantKind kind() const override { return PlantKind::PendulumCartBeam; }
  int dof() const override { return 3; }
  std::span<const CoordinateInfo> coordinates() const override;
  DofMat massMatrix(const DofVec& q) const override;
  void massMatrixDerivatives(const DofVec& q, DofMat* dM) const override;
  double potential(const DofVec& q) const override;
  DofVec potentialGradient(const DofVec& q) const override;
  void dynamics(const DofVec& q, const DofVec& qdot, DofMat& M, DofVec& F) const override;
  DofVec effortDirection() const override;
  int drivenCoordinate() const override { return 1; }  // psi
  LinearPlant linearization() const override;
  const char* failure(const State& s) const override;
  std::vector<ParamInfo> params() const override;
  // The parameters' table (sim/param_fields.h): params() and the registry's overrides.
  static std::span<const ParamField<Params>> paramFields();

  const Params& parameters() const { return p_; }
  double theta1() const { return theta1_; }

 private:
  Params p_;
  double theta1_;  // kg m^2, m1 l1^2 / 12
};

}  // namespace balance::sim
