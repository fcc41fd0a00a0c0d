#pragma once
// Checks every plant must pass, written once: the Lagrangian pieces agree with finite
// differences of themselves, the hand-derived linearization equals a numeric Jacobian of
// the nonlinear equations, and the free plant conserves energy; and the hanging release the
// small-oscillation period tests start from.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <numbers>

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

// The small-oscillation period about the hanging equilibrium: coordinate i released from rest
// at pi + amp (amp = 1e-4, the rest at 0), stepped with no input at dt = period / 2000, is back
// at pi + amp after one period (to 1e-6 amp) and, when asked, at pi - amp half a period later
// (to 1e-3 amp).
inline void expectHangingPeriod(std::shared_ptr<const Plant> p, int i, double period,
                                Actuation a = Actuation::Effort, bool half_period_too = true) {
  const double amp = 1e-4;
  SimulationSpec spec;
  spec.actuation = a;
  spec.initial = State::Zero(2 * p->dof());
  spec.initial[i] = std::numbers::pi + amp;
  spec.dt = period / 2000;
  Simulation s(std::move(p), spec);
  for (int k = 0; k < 2000; ++k) s.step(0.0);
  EXPECT_NEAR(s.state()[i] - std::numbers::pi, amp, 1e-6 * amp + 1e-9);
  if (!half_period_too) return;
  for (int k = 0; k < 1000; ++k) s.step(0.0);
  EXPECT_NEAR(s.state()[i] - std::numbers::pi, -amp, 1e-3 * amp);
}

}  // namespace balance::sim::testing
