#pragma once
// The stick of paper 001 (Stepan & Takacs): a uniform stick of mass m and length l balanced
// on a massless base that moves horizontally under a force Q.
//
// Coordinates q = (x, phi): x is the base's horizontal position (m), phi the stick's angle
// from vertical (rad), positive when the top leans towards +x. The stick's centre is at
// (x + l/2 sin(phi), l/2 cos(phi)):
//   T = 1/2 m xdot^2 + 1/2 m l cos(phi) xdot phidot + 1/2 (m l^2/3) phidot^2,
//   V = m g l/2 cos(phi).
// Linearized, this is paper 001 eq. 2.1; eliminating x gives eq. 2.5:
//   phiddot - 6g/l phi = -6/(m l) Q.

#include "sim/param_fields.h"
#include "sim/plant.h"

namespace balance::sim {

class StickCart final : public Plant {
 public:
  struct Params {
    double m = 0.1;           // kg, stick mass (paper 001, Fig. 3 caption)
    double l = 0.3;           // m, stick length (paper 001, Fig. 3 caption)
    double g = 9.81;          // m/s^2
    double phi_max = 0.5236;  // rad, failure when |phi| exceeds it (30 deg)
    double x_max = 1e9;       // m, failure when the base leaves |x| <= x_max (default: no track)
  };

  explicit StickCart(const Params& p) : p_(p) {}

  PlantKind kind() const override { return PlantKind::StickCart; }
  int dof() const override { return 2; }
  std::span<const CoordinateInfo> coordinates() const override;
  DofMat massMatrix(const DofVec& q) const override;
  void massMatrixDerivatives(const DofVec& q, DofMat* dM) const override;
  double potential(const DofVec& q) const override;
  DofVec potentialGradient(const DofVec& q) const override;
  DofVec effortDirection() const override;
  int drivenCoordinate() const override { return 0; }  // x
  LinearPlant linearization() const override;
  const char* failure(const State& s) const override;
  std::vector<ParamInfo> params() const override;
  // The parameters' table (sim/param_fields.h): params() and the registry's overrides.
  static std::span<const ParamField<Params>> paramFields();

  const Params& parameters() const { return p_; }

 private:
  Params p_;
};

}  // namespace balance::sim
