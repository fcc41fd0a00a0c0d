#include "sim/lagrangian.h"

namespace balance::sim {

// With Gamma symmetric in j, k: h = sum_k qdot_k (dM_k qdot) - 1/2 (qdot^T dM_i qdot)_i,
// 2 dof matrix-vector products instead of the dof^3 triple sum.
// Plain loops: Eigen's products on dynamic-size-with-maximum objects go through its general
// kernels, several times slower at this size.
DofVec velocityTerms(const DofMat* dM, int dof, const DofVec& qdot) {
  double h[kMaxDof] = {};
  for (int k = 0; k < dof; ++k) {
    double v[kMaxDof];
    double qv = 0.0;
    for (int i = 0; i < dof; ++i) {
      double s = 0.0;
      for (int j = 0; j < dof; ++j) s += dM[k](i, j) * qdot[j];
      v[i] = s;
      qv += qdot[i] * s;
    }
    for (int i = 0; i < dof; ++i) h[i] += qdot[k] * v[i];
    h[k] -= 0.5 * qv;
  }
  DofVec out(dof);
  for (int i = 0; i < dof; ++i) out[i] = h[i];
  return out;
}

}  // namespace balance::sim
