#pragma once
// Small fixed-capacity vectors and matrices for the plants' states.
//
// Every plant here has at most three generalized coordinates, so states are stored in
// Eigen objects with a fixed maximum size: no heap allocation on the simulation path.

#include <Eigen/Core>

namespace balance::sim {

inline constexpr int kMaxDof = 3;
inline constexpr int kMaxState = 2 * kMaxDof;

// Generalized coordinates q, velocities q-dot, or generalized forces (length = dof).
using DofVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
// Mass matrix and friends (dof x dof).
using DofMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;
// A plant's state: [q_0 .. q_{n-1}, qdot_0 .. qdot_{n-1}] (length = 2 dof).
using State = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxState, 1>;

}  // namespace balance::sim
