#pragma once
// Model 1 of paper 000 (Buza & Insperger): a ball rolling on a see-saw pivoted at its centre.
//
// Coordinates q = (x, psi): x is the ball's position along the beam from the pivot (m),
// psi the beam's angle from horizontal (rad, counterclockwise, so psi > 0 raises the +x end).
//
// Ball model: a ball of mass m2 whose centre moves on the beam's line through the pivot
// (ball radius small against the beam), with rotational inertia J = rolling * m2 * r^2 when
// it rolls without slipping. In that limit the ball's spin adds 1/2 rolling m2 xdot^2 to the
// kinetic energy:
//   T = 1/2 m2 (1 + rolling) xdot^2 + 1/2 (theta1 + m2 x^2) psidot^2,
//   V = m2 g x sin(psi),        theta1 = m1 l1^2 / 12 (paper 000, below eq. 16).
// rolling = 0 is the paper's choice (a point mass: eq. 1 and eq. 16 come out exactly as the
// linearization); rolling = 0.4 is a solid sphere. The torque Q acts on the beam as the
// generalized force -Q on psi (paper 000 eq. 16).

#include <array>

#include "sim/param_fields.h"
#include "sim/plant.h"

namespace balance::sim {

class BallBeam final : public Plant {
 public:
  struct Params {
    double m1 = 2.0;          // kg, see-saw (beam) mass (paper 000 sec. 3.4)
    double l1 = 2.0;          // m, see-saw length; pivot at its centre (paper 000 sec. 3.4)
    double m2 = 1.0;          // kg, ball mass (paper 000 sec. 3.4)
    double rolling = 0.0;     // 1, ball inertia J/(m2 r^2): 0 point mass (paper), 0.4 sphere
    double g = 9.81;          // m/s^2, gravitational acceleration
    double x_max = 1.0;       // m, failure when |x| exceeds it (default l1/2: off the beam)
    double psi_max = 0.5236;  // rad, see-saw mechanical stop (30 deg): failure beyond it
  };

  explicit BallBeam(const Params& p);

  PlantKind kind() const override { return PlantKind::BallBeam; }
  int dof() const override { return 2; }
  std::span<const CoordinateInfo> coordinates() const override;
  DofMat massMatrix(const DofVec& q) const override;
  void massMatrixDerivatives(const DofVec& q, DofMat* dM) const override;
  double potential(const DofVec& q) const override;
  DofVec potentialGradient(const DofVec& q) const override;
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
  double theta1_;  // kg m^2, beam inertia about the pivot
};

}  // namespace balance::sim
