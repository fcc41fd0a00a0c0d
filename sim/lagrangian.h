#pragma once
// Equations of motion of a holonomic, frictionless mechanical system from its Lagrangian
// L = 1/2 qdot^T M(q) qdot - V(q):
//
//   M(q) qddot + h(q, qdot) + dV/dq = Q_gen,
//   h_i = sum_jk Gamma_ijk qdot_j qdot_k,
//   Gamma_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i)   (Christoffel symbols).
//
// Writing every plant in this one form lets the generic pieces (kinematic actuation,
// impulsive velocity updates, energy, linearization checks) be written once.

#include "sim/types.h"

namespace balance::sim {

// h(q, qdot) given M's partial derivatives dM[k] = dM/dq_k.
DofVec velocityTerms(const DofMat* dM, int dof, const DofVec& qdot);

}  // namespace balance::sim
