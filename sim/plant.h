#pragma once
// The mechanical models of the papers, behind one interface.
//
// A plant is a constant description (its Params, fixed at construction) plus equations of
// motion in Lagrangian form (sim/lagrangian.h). The changing state lives outside, in a
// State vector [q, qdot], and is passed in explicitly.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/types.h"

namespace balance::sim {

enum class PlantKind { BallBeam, PendulumCartBeam, StickCart, ReactionWheel };

// One generalized coordinate: its name as the papers write it and its unit.
struct CoordinateInfo {
  std::string_view name;  // "x", "psi", "phi"
  std::string_view unit;  // "m" or "rad"
  std::string_view doc;
};

// One plant parameter, addressable by name (CLI --param, protocol files).
struct ParamInfo {
  std::string_view name;  // as in the papers: m1, l1, J_A, ...
  std::string_view unit;  // SI
  std::string_view doc;   // meaning and source
  double value;           // current value
};

// Linearization about the balanced equilibrium q = 0, qdot = 0:
//   M0 qddot + S0 q = b * effort
// (the papers' eq. 16, 31-33, paper 001 eq. 2.1, paper 003 eq. 1-2).
struct LinearPlant {
  DofMat M0;
  DofMat S0;
  DofVec b;  // generalized force per unit of torque/force effort
};

class Plant {
 public:
  virtual ~Plant() = default;

  virtual PlantKind kind() const = 0;
  virtual int dof() const = 0;
  virtual std::span<const CoordinateInfo> coordinates() const = 0;

  // Lagrangian pieces (sim/lagrangian.h).
  virtual DofMat massMatrix(const DofVec& q) const = 0;
  // dM/dq_k for k = 0..dof-1, written into dM[0..dof-1].
  virtual void massMatrixDerivatives(const DofVec& q, DofMat* dM) const = 0;
  virtual double potential(const DofVec& q) const = 0;
  virtual DofVec potentialGradient(const DofVec& q) const = 0;

  // Generalized force per unit of effort (torque on the see-saw or wheel, force on the base).
  virtual DofVec effortDirection() const = 0;
  // Coordinate driven by the kinematic actuation schemes (see-saw angle psi, base position
  // x), or -1 if the plant has none (reaction wheel: torque only).
  virtual int drivenCoordinate() const = 0;

  // Exact linearization, derived by hand in each plant's source (tested against a numeric
  // Jacobian of the nonlinear equations and against the papers' printed matrices).
  virtual LinearPlant linearization() const = 0;

  // The failure predicate: nullptr while the trial may go on, otherwise a short reason
  // ("ball left the beam"). Limits are plant parameters, so they can be overridden.
  virtual const char* failure(const State& s) const = 0;

  virtual std::vector<ParamInfo> params() const = 0;

  // M(q) and the unforced generalized forces -h(q, qdot) - dV/dq together: what one
  // evaluation of the equations of motion needs. The default assembles them from the pieces
  // above; a plant may override it to share trigonometry (tested equal to the pieces).
  virtual void dynamics(const DofVec& q, const DofVec& qdot, DofMat& M, DofVec& F) const;

  // Total mechanical energy T + V (J).
  double energy(const State& s) const;
  // Unforced generalized acceleration terms: -h(q, qdot) - dV/dq.
  DofVec freeForces(const DofVec& q, const DofVec& qdot) const;

  int stateSize() const { return 2 * dof(); }
  // Index of a coordinate by name ("psi"), or -1.
  int coordinateIndex(std::string_view name) const;
  // Name of state component i: a coordinate ("x") or a velocity ("x_dot").
  std::string stateName(int i) const;
  std::string stateUnit(int i) const;
  // Index of a state component by name ("x", "x_dot"), or -1.
  int stateIndex(std::string_view name) const;
};

}  // namespace balance::sim
