#pragma once
// The eigenvalues of a real square matrix: the one place that instantiates Eigen's
// EigenSolver<MatrixXd> (Hessenberg reduction and the real Schur QR iteration).
//
// Why a function of its own: each file that instantiates EigenSolver<MatrixXd> pays about
// 30 s of compile CPU in the sanitizer build (measured: sim/analysis/sampled_map.cpp, 76
// lines, 48 s; docs/development.md, "How fast the tests are"); spectra, polynomial roots,
// companion matrices, sampled-data multipliers and the tests' second methods all want the
// same call. The result is the call's own, bit for bit.

#include <Eigen/Core>

namespace balance::sim {

// Every eigenvalue of the square matrix A, in Eigen's order (eigenvectors not computed).
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A);

}  // namespace balance::sim
