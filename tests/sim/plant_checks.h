#pragma once
// Checks every plant must pass, written once: the Lagrangian pieces agree with finite
// differences of themselves, the hand-derived linearization equals a numeric Jacobian of
// the nonlinear equations, and the free plant conserves energy.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>

#include "sim/actuation.h"
#include "sim/plant.h"
#include "sim/simulation.h"

namespace balance::sim::testing {

// Central difference step for the numeric Jacobians; truncation error ~h^2 ~ 1e-10.
inline constexpr double kFdStep = 1e-5;

// dM/dq_k and dV/dq against central differences at a generic configuration q.
inline void expectLagrangianConsistent(const Plant& p, const DofVec& q) {
  const int n = p.dof();
  DofMat dM[kMaxDof];
  p.massMatrixDerivatives(q, dM);
  const DofVec gradV = p.potentialGradient(q);
  for (int k = 0; k < n; ++k) {
    DofVec qp = q, qm = q;
    qp[k] += kFdStep;
    qm[k] -= kFdStep;
    const DofMat numeric = (p.massMatrix(qp) - p.massMatrix(qm)) / (2 * kFdStep);
    EXPECT_LT((numeric - dM[k]).cwiseAbs().maxCoeff(), 1e-8) << "dM/dq_" << k;
    const double dV = (p.potential(qp) - p.potential(qm)) / (2 * kFdStep);
    EXPECT_NEAR(dV, gradV[k], 1e-8) << "dV/dq_" << k;
  }
  // M symmetric positive definite.
  const DofMat M = p.massMatrix(q);
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<DofMat>(M).eigenvalues().minCoeff(), 0.0);
}

// The nonlinear equations M(q) qdd = -h(q, qd) - dV/dq + b Q, differentiated numerically at
// the equilibrium, must give M0 qdd + S0 q = b Q: d(qdd)/dq = -M0^-1 S0, d(qdd)/dQ = M0^-1 b,
// d(qdd)/dqd = 0 (no friction, no velocity terms at rest).
inline void expectLinearizationMatchesJacobian(const Plant& p) {
  const int n = p.dof();
  const LinearPlant lin = p.linearization();
  auto qdd = [&](const DofVec& q, const DofVec& qd, double Q) -> DofVec {
    const DofVec rhs = p.freeForces(q, qd) + p.effortDirection() * Q;
    return p.massMatrix(q).llt().solve(rhs);
  };
  const DofVec zero = DofVec::Zero(n);
  const DofMat M0inv = lin.M0.inverse();
  const DofMat expected_dq = -M0inv * lin.S0;
  for (int k = 0; k < n; ++k) {
    DofVec qp = zero, qm = zero;
    qp[k] = kFdStep;
    qm[k] = -kFdStep;
    const DofVec col = (qdd(qp, zero, 0) - qdd(qm, zero, 0)) / (2 * kFdStep);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(col[i], expected_dq(i, k), 1e-7 * (1 + std::abs(expected_dq(i, k))))
          << "d qdd_" << i << " / d q_" << k;
    }
    const DofVec vcol = (qdd(zero, qp, 0) - qdd(zero, qm, 0)) / (2 * kFdStep);
    EXPECT_LT(vcol.cwiseAbs().maxCoeff(), 1e-7) << "velocity terms at rest";
  }
  const DofVec dQ = (qdd(zero, zero, kFdStep) - qdd(zero, zero, -kFdStep)) / (2 * kFdStep);
  const DofVec expected_dQ = M0inv * lin.b;
  for (int i = 0; i < n; ++i) EXPECT_NEAR(dQ[i], expected_dQ[i], 1e-8);
  // Also the mass matrix itself at rest.
  EXPECT_LT((p.massMatrix(zero) - lin.M0).cwiseAbs().maxCoeff(), 1e-14);
}

// Energy drift of the free plant (zero torque/force) from `initial` over `seconds`.
inline double relativeEnergyDrift(std::shared_ptr<const Plant> p, const State& initial,
                                  double seconds, double dt = 1e-3) {
  SimulationSpec spec;
  spec.actuation = Actuation::Effort;
  spec.dt = dt;
  spec.initial = initial;
  Simulation s(p, spec);
  const double e0 = p->energy(initial);
  double worst = 0.0;
  double scale = std::abs(e0);
  // Energy scale: the largest of |E0| and the kinetic energy reached, so E0 = 0 still works.
  const auto steps = static_cast<long>(seconds / dt);
  for (long k = 0; k < steps; ++k) {
    s.step(0.0);
    const double e = p->energy(s.state());
    worst = std::max(worst, std::abs(e - e0));
    const int nd = p->dof();
    const DofVec qd = s.state().tail(nd);
    scale = std::max(scale, 0.5 * qd.dot(p->massMatrix(s.state().head(nd)) * qd));
  }
  return worst / scale;
}

}  // namespace balance::sim::testing
