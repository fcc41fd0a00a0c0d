#include "sim/analysis/eigenvalues.h"

#include <Eigen/Eigenvalues>

namespace balance::sim {

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, /*computeEigenvectors=*/false).eigenvalues();
}

}  // namespace balance::sim
