#include "sim/analysis/state_space.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "sim/spec_error.h"

namespace balance::sim {

StateSpace stateSpace(const Plant& plant, Actuation a, const ServoSpec& servo) {
  const LinearPlant lin = plant.linearization();
  const int n = plant.dof();
  const Eigen::MatrixXd M = lin.M0, S = lin.S0;
  StateSpace ss;
  ss.order = kinematicOrder(a);
  if (ss.order < 0) {
    const Eigen::MatrixXd Minv = M.inverse();
    ss.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    ss.A.topRightCorner(n, n).setIdentity();
    ss.A.bottomLeftCorner(n, n) = -Minv * S;
    ss.B = Eigen::VectorXd::Zero(2 * n);
    ss.B.tail(n) = Minv * Eigen::VectorXd(lin.b);
    ss.J = Eigen::VectorXd::Zero(2 * n);
    for (int i = 0; i < 2 * n; ++i) ss.plant_state.push_back(i);
    return ss;
  }
  const int c = plant.drivenCoordinate();
  ss.driven = c;
  std::vector<int> f;
  for (int i = 0; i < n; ++i) {
    if (i != c) f.push_back(i);
  }
  const int nf = static_cast<int>(f.size());
  Eigen::MatrixXd Mff(nf, nf), Sff(nf, nf), Sfall(nf, n);
  Eigen::VectorXd Mfc(nf), Sfc(nf);
  for (int i = 0; i < nf; ++i) {
    for (int j = 0; j < nf; ++j) {
      Mff(i, j) = M(f[i], f[j]);
      Sff(i, j) = S(f[i], f[j]);
    }
    for (int j = 0; j < n; ++j) Sfall(i, j) = S(f[i], j);
    Mfc[i] = M(f[i], c);
    Sfc[i] = S(f[i], c);
  }
  const Eigen::MatrixXd Minv = Mff.inverse();
  if (servoActs(servo, a)) {
    // x = (q, qdot): c'' = a_c x + b_c u from the servo, the free coordinates driven by it.
    ss.servo = true;
    ss.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    ss.A.topRightCorner(n, n).setIdentity();
    const double wn = servo.wn;
    double b_c = 0.0;
    if (ss.order == 0) {
      ss.A(n + c, c) = -wn * wn;
      ss.A(n + c, n + c) = -2.0 * wn;
      b_c = wn * wn;
    } else {
      ss.A(n + c, n + c) = -wn;
      b_c = wn;
    }
    const Eigen::MatrixXd rows = -Minv * Sfall;
    const Eigen::VectorXd bf = -Minv * Mfc;
    ss.B = Eigen::VectorXd::Zero(2 * n);
    ss.B[n + c] = b_c;
    for (int i = 0; i < nf; ++i) {
      ss.A.row(n + f[i]) = bf[i] * ss.A.row(n + c);
      ss.A.row(n + f[i]).head(n) += rows.row(i);
      ss.B[n + f[i]] = bf[i] * b_c;
    }
    ss.J = Eigen::VectorXd::Zero(2 * n);
    for (int i = 0; i < 2 * n; ++i) ss.plant_state.push_back(i);
  } else if (ss.order == 2) {
    // x = (q, qdot): all coordinates with c'' = u.
    ss.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    ss.A.topRightCorner(n, n).setIdentity();
    const Eigen::MatrixXd rows = -Minv * Sfall;
    for (int i = 0; i < nf; ++i) ss.A.row(n + f[i]).head(n) = rows.row(i);
    ss.B = Eigen::VectorXd::Zero(2 * n);
    const Eigen::VectorXd bf = -Minv * Mfc;
    for (int i = 0; i < nf; ++i) ss.B[n + f[i]] = bf[i];
    ss.B[n + c] = 1.0;
    ss.J = Eigen::VectorXd::Zero(2 * n);
    for (int i = 0; i < 2 * n; ++i) ss.plant_state.push_back(i);
  } else if (ss.order == 1) {
    // x = (q, qdot_f): c' = u.
    const int size = n + nf;
    ss.A = Eigen::MatrixXd::Zero(size, size);
    for (int i = 0; i < nf; ++i) ss.A(f[i], n + i) = 1.0;
    ss.A.bottomLeftCorner(nf, n) = -Minv * Sfall;
    ss.B = Eigen::VectorXd::Zero(size);
    ss.B[c] = 1.0;
    ss.J = Eigen::VectorXd::Zero(size);
    ss.J.tail(nf) = -Minv * Mfc;
    for (int i = 0; i < n; ++i) ss.plant_state.push_back(i);
    for (int i = 0; i < nf; ++i) ss.plant_state.push_back(n + f[i]);
  } else {
    // x = (q_f, qdot_f): c = u.
    ss.A = Eigen::MatrixXd::Zero(2 * nf, 2 * nf);
    ss.A.topRightCorner(nf, nf).setIdentity();
    ss.A.bottomLeftCorner(nf, nf) = -Minv * Sff;
    ss.B = Eigen::VectorXd::Zero(2 * nf);
    ss.B.tail(nf) = -Minv * Sfc;
    ss.J = Eigen::VectorXd::Zero(2 * nf);
    ss.J.head(nf) = -Minv * Mfc;
    for (int i = 0; i < nf; ++i) ss.plant_state.push_back(f[i]);
    for (int i = 0; i < nf; ++i) ss.plant_state.push_back(n + f[i]);
  }
  return ss;
}

Eigen::RowVectorXd feedbackRow(const StateSpace& ss, const Plant& plant, const Gains& g) {
  const int n = plant.dof();
  Eigen::RowVectorXd K = Eigen::RowVectorXd::Zero(ss.size());
  for (int i = 0; i < 2 * n; ++i) {
    const double k = i < n ? g.P[i] : g.D[i - n];
    if (k == 0.0) continue;
    int at = -1;
    for (int j = 0; j < ss.size(); ++j) {
      if (ss.plant_state[j] == i) at = j;
    }
    if (at < 0 || (ss.driven >= 0 && (i == ss.driven || i == n + ss.driven))) {
      throw SpecError("gain on " + plant.stateName(i) +
                      ", which the actuation scheme drives (it carries no gain)");
    }
    K[at] = k;
  }
  return K;
}

State plantStateOf(const StateSpace& ss, const Plant& plant, const Eigen::VectorXd& x, double u) {
  const int n = plant.dof();
  State s = State::Zero(2 * n);
  for (int j = 0; j < ss.size(); ++j) {
    if (ss.plant_state[j] >= 0) s[ss.plant_state[j]] = x[j];
  }
  if (ss.order == 0 && !ss.servo) s[ss.driven] = u;
  if (ss.order == 1 && !ss.servo) s[n + ss.driven] = u;
  return s;
}

int dropUnobserved(StateSpace& ss, Eigen::RowVectorXd& K) {
  int dropped = 0;
  for (bool again = true; again;) {
    again = false;
    for (int j = 0; j < ss.size(); ++j) {
      if (ss.A.col(j).lpNorm<Eigen::Infinity>() != 0.0 || K[j] != 0.0) continue;
      const int m = ss.size() - 1;
      std::vector<int> keep;
      for (int i = 0; i <= m; ++i) {
        if (i != j) keep.push_back(i);
      }
      Eigen::MatrixXd A(m, m);
      Eigen::VectorXd B(m), Jv(m);
      Eigen::RowVectorXd Kr(m);
      std::vector<int> ps;
      for (int r = 0; r < m; ++r) {
        for (int c = 0; c < m; ++c) A(r, c) = ss.A(keep[r], keep[c]);
        B[r] = ss.B[keep[r]];
        Jv[r] = ss.J[keep[r]];
        Kr[r] = K[keep[r]];
        ps.push_back(ss.plant_state[keep[r]]);
      }
      ss.A = A;
      ss.B = B;
      ss.J = Jv;
      ss.plant_state = ps;
      K = Kr;
      ++dropped;
      again = true;
      break;
    }
  }
  return dropped;
}

int controllabilityRank(const StateSpace& ss) {
  const int n = ss.size();
  Eigen::MatrixXd Ctrb(n, n);
  Eigen::VectorXd v = ss.B;
  if (ss.J.size() == n) v += ss.A * ss.J;
  for (int k = 0; k < n; ++k) {
    const double norm = v.norm();
    Ctrb.col(k) = norm > 0.0 ? Eigen::VectorXd(v / norm) : v;
    v = ss.A * v;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Ctrb);
  const Eigen::VectorXd sv = svd.singularValues();
  int rank = 0;
  for (int i = 0; i < sv.size(); ++i) {
    if (sv[i] > 1e-9 * sv[0]) ++rank;
  }
  return rank;
}

}  // namespace balance::sim
