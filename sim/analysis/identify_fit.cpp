#include "sim/analysis/identify_fit.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "sim/lag_chain.h"

namespace balance::sim::identify_detail {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kInf = std::numeric_limits<double>::infinity();
// The plain (warm-start) grid correlates every 5th sample: enough for the unwhitened,
// low-pass signals, and 5x cheaper. The whitened searches use every sample.
constexpr int kWarmStride = 5;
// After the first whitened pass the delay moves little: later passes search +-20 ms.
constexpr double kNearHalfWidth = 0.02;  // s
constexpr int kMaxIterations = 12;
// The gamma kernel's criterion is smooth in its mode: a 5 ms grid, then golden section.
constexpr double kGammaGrid = 0.005;  // s
// chi-square(1) 95 % point, for the profile likelihood.
constexpr double kChi2_95 = 3.841458820694124;

// Least squares G theta = c: returns J = vv - c' theta (vv when G is singular).
double solveLs(const MatrixXd& G, const VectorXd& c, double vv, VectorXd& theta, bool& ok) {
  Eigen::LDLT<MatrixXd> ldlt(G);
  ok = ldlt.info() == Eigen::Success && ldlt.isPositive() &&
       ldlt.vectorD().minCoeff() > 1e-14 * std::max(1e-300, ldlt.vectorD().maxCoeff());
  if (!ok) {
    theta = VectorXd::Zero(c.size());
    return vv;
  }
  theta = ldlt.solve(c);
  return vv - c.dot(theta);
}

// Golden-section minimum of f on [a, b] to tol; returns the argument, f's value in fmin.
template <typename F>
double goldenMin(F&& f, double a, double b, double tol, double& fmin) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = f(d);
    }
  }
  const double fa = f(a), fb = f(b);
  double x = fc < fd ? c : d;
  fmin = std::min(fc, fd);
  if (fa < fmin) x = a, fmin = fa;
  if (fb < fmin) x = b, fmin = fb;
  return x;
}

// The criterion of a discrete delay on whitened signals W (regressors) and v (target):
// J(steps) = min_theta sum_{k in window} (v_k - theta' W(k - steps))^2.
class ShiftSearch {
  // W's rows k - m and v's rows k for k in the window.
  MatrixXd::ConstRowsBlockXpr block(long m) const { return W_.middleRows(w_.k0 - m, w_.length()); }
  VectorXd::ConstSegmentReturnType target() const { return v_.segment(w_.k0, w_.length()); }

 public:
  ShiftSearch(const MatrixXd& W, const VectorXd& v, Window w)
      : W_(W), v_(v), w_(w), vv_(v.segment(w.k0, w.length()).squaredNorm()) {}

  // The best whole shift in [lo, hi] (cross-correlations over every stride-th sample).
  long best(long lo, long hi, int stride, double& J) const {
    const long L = w_.length();
    const int g = static_cast<int>(W_.cols());
    MatrixXd G = block(lo).transpose() * block(lo);
    long best_m = lo;
    J = kInf;
    VectorXd c(g), theta;
    const long count = (L + stride - 1) / stride;
    for (long m = lo; m <= hi; ++m) {
      if (m > lo) {  // slide the window of W rows [k0 - m, k1 - m) down by one
        const auto in = W_.row(w_.k0 - m);
        const auto out = W_.row(w_.k1 - m);
        G.noalias() += in.transpose() * in;
        G.noalias() -= out.transpose() * out;
      }
      for (int j = 0; j < g; ++j) {
        using Strided = Eigen::Map<const VectorXd, 0, Eigen::InnerStride<>>;
        const Strided a(W_.col(j).data() + (w_.k0 - m), count, Eigen::InnerStride<>(stride));
        const Strided b(v_.data() + w_.k0, count, Eigen::InnerStride<>(stride));
        c[j] = stride * a.dot(b);
      }
      bool ok = false;
      const double Jm = solveLs(G, c, vv_, theta, ok);
      if (ok && Jm < J) {
        J = Jm;
        best_m = m;
      }
    }
    return best_m;
  }

  // The best fractional shift in [m - 1, m + 1] within [lo, hi]; theta and J at it.
  double refine(long m, double lo, double hi, double& steps, VectorXd& theta, bool& ok) const {
    double J = kInf;
    ok = false;
    for (long a = m - 1; a <= m; ++a) {
      if (a + 1 < lo || a > hi || a < 0) continue;
      const MatrixXd A = block(a).transpose() * block(a);
      const MatrixXd B = block(a + 1).transpose() * block(a + 1);
      const MatrixXd C = block(a).transpose() * block(a + 1);
      const MatrixXd Cs = C + C.transpose();
      const VectorXd ca = block(a).transpose() * target();
      const VectorXd cb = block(a + 1).transpose() * target();
      const auto crit = [&](double f) {
        const MatrixXd G = (1 - f) * (1 - f) * A + (1 - f) * f * Cs + f * f * B;
        const VectorXd c = (1 - f) * ca + f * cb;
        VectorXd th;
        bool good = false;
        const double j = solveLs(G, c, vv_, th, good);
        return good ? j : kInf;
      };
      const double f_lo = std::max(0.0, lo - a), f_hi = std::min(1.0, hi - a);
      if (f_lo > f_hi) continue;
      double Jf = kInf;
      const double f = goldenMin(crit, f_lo, f_hi, 1e-5, Jf);
      if (Jf < J) {
        J = Jf;
        steps = a + f;
      }
    }
    if (std::isfinite(J)) J = at(steps, theta, ok);
    return J;
  }

  // J and theta at a fractional shift, summed directly.
  double at(double steps, VectorXd& theta, bool& ok) const {
    const long m = static_cast<long>(std::floor(steps));
    const double f = steps - m;
    const MatrixXd X = (1 - f) * block(m) + f * block(m + 1);
    return solveLs(X.transpose() * X, X.transpose() * target(), vv_, theta, ok);
  }

  double vv() const { return vv_; }

 private:
  const MatrixXd& W_;
  const VectorXd& v_;
  Window w_;
  double vv_;
};

// J at a gamma kernel of mode tau on the noise model `ar` (the chain re-run at each tau).
double gammaCriterion(const FitSetup& s, const MatrixXd& S, const VectorXd& vw, const ArNoise& ar,
                      double tau, VectorXd& theta, bool& ok) {
  const MatrixXd X = whiten(ar, gammaFilter(S, s.model.gamma_n, tau, s.dt));
  const auto Xw = X.middleRows(s.window.k0, s.window.length());
  const auto v = vw.segment(s.window.k0, s.window.length());
  return solveLs(Xw.transpose() * Xw, Xw.transpose() * v, v.squaredNorm(), theta, ok);
}

Eigen::MatrixXd regressors(const FitSetup& s, const MatrixXd& S, double tau) {
  if (s.model.form == ControllerForm::Gamma) return gammaFilter(S, s.model.gamma_n, tau, s.dt);
  return delayed(S, tau / s.dt);
}

// The joint fit of a discrete delay (pd, pda, and pd-lag at a fixed lag: S already lagged).
Fit fitDiscrete(const FitSetup& s, const MatrixXd& S, const VectorXd& mv, const Fit* warm,
                double half_width) {
  const double lo = s.tau_lo / s.dt, hi = s.tau_hi / s.dt;  // in steps
  const long m_lo = static_cast<long>(std::floor(lo + 1e-9));
  const long m_hi = static_cast<long>(std::ceil(hi - 1e-9));
  Fit fit;
  double steps = 0.0;
  bool ok = false;
  if (warm != nullptr) {
    steps = std::clamp(warm->tau / s.dt, lo, hi);
    fit.theta = warm->theta;
  } else {
    ShiftSearch plain(S, mv, s.window);
    double J = kInf;
    const long m = plain.best(m_lo, m_hi, kWarmStride, J);
    plain.refine(m, lo, hi, steps, fit.theta, ok);
    if (!ok) return fit;
  }
  double J_prev = kInf;
  for (int it = 0; it < kMaxIterations; ++it) {
    const VectorXd r = mv - delayed(S, steps) * fit.theta;
    fit.noise = fitArNoise(r, s.window.k0, s.window.k1, s.ar_max);
    const MatrixXd W = whiten(fit.noise, S);
    const VectorXd v = whiten(fit.noise, mv);
    const ShiftSearch search(W, v, s.window);
    long a = m_lo, b = m_hi;
    if (it > 0 || warm != nullptr) {
      const double hw = std::max(2.0, (it == 0 ? half_width : kNearHalfWidth) / s.dt);
      a = std::max(m_lo, static_cast<long>(std::floor(steps - hw)));
      b = std::min(m_hi, static_cast<long>(std::ceil(steps + hw)));
    }
    double Jm = kInf;
    const long m = search.best(a, b, 1, Jm);
    double new_steps = steps;
    VectorXd theta;
    const double J = search.refine(m, lo, hi, new_steps, theta, ok);
    if (!ok) return fit;
    const bool settled = std::abs(new_steps - steps) < 1e-4 && J_prev - J <= 1e-10 * J;
    steps = new_steps;
    fit.theta = theta;
    fit.J = J;
    J_prev = J;
    if (settled) break;
  }
  fit.tau = steps * s.dt;
  fit.ok = true;
  return fit;
}

Fit fitGamma(const FitSetup& s, const MatrixXd& S, const VectorXd& mv, const Fit* warm,
             double half_width) {
  const double lo = std::max(s.tau_lo, s.dt), hi = s.tau_hi;
  Fit fit;
  bool ok = false;
  double tau = lo;
  // The grid then golden section on the current noise model `ar` (white: plain least squares).
  const auto search = [&](const ArNoise& ar, double a, double b, bool grid) {
    const VectorXd vw = whiten(ar, mv);
    VectorXd theta;
    const auto J = [&](double t) {
      bool good = false;
      const double j = gammaCriterion(s, S, vw, ar, t, theta, good);
      return good ? j : kInf;
    };
    double centre = tau;
    if (grid) {
      double best = kInf;
      for (double t = a; t <= b + 1e-12; t += kGammaGrid) {
        const double j = J(t);
        if (j < best) best = j, centre = t;
      }
      a = std::max(lo, centre - kGammaGrid);
      b = std::min(hi, centre + kGammaGrid);
    }
    double Jmin = kInf;
    tau = goldenMin(J, a, b, 1e-5, Jmin);
    fit.J = gammaCriterion(s, S, vw, ar, tau, fit.theta, ok);
  };
  if (warm != nullptr) {
    tau = std::clamp(warm->tau, lo, hi);
    fit.theta = warm->theta;
  } else {
    search(ArNoise{}, lo, hi, true);
    if (!ok) return fit;
  }
  double J_prev = kInf;
  for (int it = 0; it < kMaxIterations; ++it) {
    const VectorXd r = mv - gammaFilter(S, s.model.gamma_n, tau, s.dt) * fit.theta;
    fit.noise = fitArNoise(r, s.window.k0, s.window.k1, s.ar_max);
    const double old = tau;
    if (it == 0 && warm == nullptr) {
      search(fit.noise, lo, hi, true);
    } else {
      const double hw = it == 0 ? half_width : kNearHalfWidth;
      search(fit.noise, std::max(lo, tau - hw), std::min(hi, tau + hw), it == 0);
    }
    if (!ok) return fit;
    const bool settled = std::abs(tau - old) < 1e-7 && J_prev - fit.J <= 1e-10 * fit.J;
    J_prev = fit.J;
    if (settled) break;
  }
  fit.tau = tau;
  fit.ok = true;
  return fit;
}

// pd-lag: the lag time constant by a grid then golden section over the profile of the
// discrete fit (warm-started from the best fit so far, delay searched near it).
Fit fitLag(const FitSetup& s, const MatrixXd& S, const VectorXd& mv, const Fit* warm,
           double half_width) {
  Fit best;
  const auto inner = [&](double T, const Fit* from, double hw) {
    Fit f = fitDiscrete(s, T > 0 ? lagFilter(S, T, s.dt) : S, mv, from, hw);
    f.lag = T;
    return f;
  };
  best = warm != nullptr ? inner(warm->lag, warm, half_width) : inner(0.0, nullptr, 0.0);
  if (!best.ok) return best;
  const Fit start = best;
  constexpr int kGrid = 12;
  const double h = s.lag_max / kGrid;
  for (int i = 0; i <= kGrid; ++i) {
    const Fit f = inner(i * h, &start, 0.1);
    if (f.ok && f.J < best.J) best = f;
  }
  const Fit centre = best;
  double Jmin = kInf;
  goldenMin(
      [&](double T) {
        const Fit f = inner(T, &centre, 0.03);
        if (f.ok && f.J < best.J) best = f;
        return f.ok ? f.J : kInf;
      },
      std::max(0.0, centre.lag - h), std::min(s.lag_max, centre.lag + h), 5e-4, Jmin);
  return best;
}

}  // namespace

void baseSignalRow(const Eigen::Ref<const Eigen::RowVectorXd>& y,
                   const Eigen::Ref<const Eigen::RowVectorXd>& y_prev,
                   const std::vector<Term>& terms, int dof, double dt, RowRef out) {
  for (std::size_t j = 0; j < terms.size(); ++j) {
    const int i = terms[j].coordinate;
    switch (terms[j].order) {
      case 0:
        out[j] = y[i];
        break;
      case 1:
        out[j] = y[dof + i];
        break;
      default:
        out[j] = (y[dof + i] - y_prev[dof + i]) / dt;
        break;
    }
  }
}

MatrixXd baseSignals(const MatrixXd& perceived, const std::vector<Term>& terms, int dof,
                     double dt) {
  const long n = perceived.rows();
  MatrixXd S(n, static_cast<long>(terms.size()));
  for (long k = 0; k < n; ++k) {
    baseSignalRow(perceived.row(k), perceived.row(k > 0 ? k - 1 : 0), terms, dof, dt, S.row(k));
  }
  return S;
}

MatrixXd lagFilter(const MatrixXd& x, double T, double dt) {
  MatrixXd z(x.rows(), x.cols());
  if (x.rows() == 0) return z;
  const double c = std::exp(-dt / T);
  z.row(0) = x.row(0);
  for (long k = 1; k < x.rows(); ++k) z.row(k) = c * z.row(k - 1) + (1.0 - c) * x.row(k);
  return z;
}

MatrixXd gammaFilter(const MatrixXd& x, int n, double tau, double dt) {
  const long rows = x.rows();
  const int g = static_cast<int>(x.cols());
  MatrixXd out(rows, g);
  if (rows == 0) return out;
  // sim::LagChain holds at most kMaxState signals: run it on groups of columns.
  for (int c0 = 0; c0 < g; c0 += kMaxState) {
    const int w = std::min(kMaxState, g - c0);
    LagChain chain(n, tau, dt, w);
    State u0 = x.row(0).segment(c0, w).transpose();
    chain.reset(u0);
    for (long k = 0; k < rows; ++k) {
      // The simulator reads the chain, then steps it over [t_k, t_k+1] (sim/simulation.cpp).
      if (k > 0) {
        const State u1 = x.row(k).segment(c0, w).transpose();
        chain.step(u0, u1);
        u0 = u1;
      }
      out.row(k).segment(c0, w) = chain.output().transpose();
    }
  }
  return out;
}

MatrixXd delayed(const MatrixXd& x, double steps) {
  const long n = x.rows();
  const long m = static_cast<long>(std::floor(steps));
  const double f = steps - m;
  MatrixXd out(n, x.cols());
  for (long k = 0; k < n; ++k) {
    const long a = std::max(0L, k - m), b = std::max(0L, k - m - 1);
    out.row(k) = (1 - f) * x.row(a) + f * x.row(b);
  }
  return out;
}

Fit fitController(const FitSetup& s, const MatrixXd& S, const VectorXd& mv, const Fit* warm,
                  double half_width) {
  switch (s.model.form) {
    case ControllerForm::Gamma:
      return fitGamma(s, S, mv, warm, half_width);
    case ControllerForm::PDLag:
      return fitLag(s, S, mv, warm, half_width);
    case ControllerForm::PD:
    case ControllerForm::PDA:
      break;
  }
  return fitDiscrete(s, S, mv, warm, half_width);
}

VectorXd lawOutput(const FitSetup& s, const MatrixXd& S, const Fit& f) {
  if (s.model.form == ControllerForm::PDLag && f.lag > 0) {
    return regressors(s, lagFilter(S, f.lag, s.dt), f.tau) * f.theta;
  }
  return regressors(s, S, f.tau) * f.theta;
}

VectorXd gainStandardErrors(const FitSetup& s, const MatrixXd& S, const Fit& f) {
  const MatrixXd SL =
      s.model.form == ControllerForm::PDLag && f.lag > 0 ? lagFilter(S, f.lag, s.dt) : S;
  const MatrixXd X = whiten(f.noise, regressors(s, SL, f.tau));
  const auto Xw = X.middleRows(s.window.k0, s.window.length());
  const MatrixXd G = Xw.transpose() * Xw;
  const double sigma2 = f.J / static_cast<double>(s.window.length());
  const MatrixXd inv = G.ldlt().solve(MatrixXd::Identity(G.rows(), G.cols()));
  return (sigma2 * inv.diagonal()).cwiseSqrt();
}

Interval delayProfile(const FitSetup& s, const MatrixXd& S, const VectorXd& mv, const Fit& f) {
  const MatrixXd SL =
      s.model.form == ControllerForm::PDLag && f.lag > 0 ? lagFilter(S, f.lag, s.dt) : S;
  const MatrixXd W = whiten(f.noise, SL);
  const VectorXd v = whiten(f.noise, mv);
  const ShiftSearch shift(W, v, s.window);
  const double lo = s.model.form == ControllerForm::Gamma ? std::max(s.tau_lo, s.dt) : s.tau_lo;
  const auto J = [&](double tau) {
    VectorXd theta;
    bool ok = false;
    const double j = s.model.form == ControllerForm::Gamma
                         ? gammaCriterion(s, S, v, f.noise, tau, theta, ok)
                         : shift.at(tau / s.dt, theta, ok);
    return ok ? j : kInf;
  };
  const double J0 = J(f.tau);
  const double L = static_cast<double>(s.window.length());
  // Inside while the likelihood ratio L ln(J / J0) stays below the chi-square point.
  const auto inside = [&](double tau) { return L * std::log(J(tau) / J0) <= kChi2_95; };
  Interval r;
  for (int side = -1; side <= 1; side += 2) {
    double in = f.tau, step = 1e-4;  // s: steps double until the ratio crosses
    double out = std::numeric_limits<double>::quiet_NaN();
    while (true) {
      const double t = std::clamp(f.tau + side * step, lo, s.tau_hi);
      if (!inside(t)) {
        out = t;
        break;
      }
      in = t;
      if (t == lo || t == s.tau_hi) break;  // the interval reaches the search range's end
      step *= 2;
    }
    if (!std::isnan(out)) {
      for (int i = 0; i < 30 && std::abs(out - in) > 1e-6; ++i) {
        const double mid = 0.5 * (in + out);
        (inside(mid) ? in : out) = mid;
      }
    }
    (side < 0 ? r.lo : r.hi) = in;
  }
  return r;
}

}  // namespace balance::sim::identify_detail
