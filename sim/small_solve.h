#pragma once
// Solving M x = b for the tiny symmetric positive definite mass matrices of the plants
// (dof <= 3). Eigen's general LLT on dynamic-size-with-maximum matrices costs several times
// a hand-rolled Cholesky at this size, and this runs four times per physics step.

#include <cmath>

#include "sim/types.h"

namespace balance::sim {

// x = M^-1 b into x[0..n-1] (b and x may not alias): the callers on the step's path write the
// solution where it is used, without a fixed-capacity vector's copy.
inline void solveSpdInto(const DofMat& M, const double* b, double* x) {
  const int n = static_cast<int>(M.rows());
  double L[kMaxDof][kMaxDof] = {};
  for (int j = 0; j < n; ++j) {
    double d = M(j, j);
    for (int k = 0; k < j; ++k) d -= L[j][k] * L[j][k];
    L[j][j] = std::sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      double s = M(i, j);
      for (int k = 0; k < j; ++k) s -= L[i][k] * L[j][k];
      L[i][j] = s / L[j][j];
    }
  }
  double y[kMaxDof];
  for (int i = 0; i < n; ++i) {
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= L[i][k] * y[k];
    y[i] = s / L[i][i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = y[i];
    for (int k = i + 1; k < n; ++k) s -= L[k][i] * x[k];
    x[i] = s / L[i][i];
  }
}

inline DofVec solveSpd(const DofMat& M, const DofVec& b) {
  DofVec x(M.rows());
  solveSpdInto(M, b.data(), x.data());
  return x;
}

}  // namespace balance::sim
