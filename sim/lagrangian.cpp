#include "sim/lagrangian.h"

namespace balance::sim {

DofVec velocityTerms(const DofMat* dM, int dof, const DofVec& qdot) {
  DofVec h = DofVec::Zero(dof);
  for (int i = 0; i < dof; ++i) {
    double hi = 0.0;
    for (int j = 0; j < dof; ++j) {
      for (int k = 0; k < dof; ++k) {
        const double gamma = 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k));
        hi += gamma * qdot[j] * qdot[k];
      }
    }
    h[i] = hi;
  }
  return h;
}

}  // namespace balance::sim
