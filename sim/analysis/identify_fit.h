#pragma once
// The inside of subject identification (sim/analysis/identify.h): the law's regressors, the
// joint prediction-error fit of delay, gains, lag and noise model, and the likelihood profile
// of the delay. Shared by the point estimate and the bootstrap's refits.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "sim/analysis/ar_noise.h"
#include "sim/analysis/identify.h"

namespace balance::sim::identify_detail {

// One fitted gain: the perceived signal it multiplies and the name it is reported under.
struct Term {
  std::string name;
  std::string unit;
  int coordinate = 0;
  int order = 0;       // 0 position, 1 velocity, 2 acceleration
  double scale = 1.0;  // physical gain = scale * reported value
};

// The gains to fit (IdentifyOptions::gains) resolved against the plant's gain table.
std::vector<Term> resolveTerms(const Plant& plant, Actuation a, const IdentifyOptions& o);

// A row of a column-major matrix (or a row vector).
using RowRef = Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;

// The signal each term multiplies, before any delay: perceived q_i, q_i', or the backward
// difference (q_i'(t_k) - q_i'(t_{k-1})) / dt for q_i''. One row.
void baseSignalRow(const Eigen::Ref<const Eigen::RowVectorXd>& y,
                   const Eigen::Ref<const Eigen::RowVectorXd>& y_prev,
                   const std::vector<Term>& terms, int dof, double dt, RowRef out);
// Every row (steps x terms); row 0 uses itself as its predecessor.
Eigen::MatrixXd baseSignals(const Eigen::MatrixXd& perceived, const std::vector<Term>& terms,
                            int dof, double dt);

// First-order lag z_k = c z_{k-1} + (1 - c) x_k, c = exp(-dt/T), z_0 = x_0 (sim/subject_model.h).
Eigen::MatrixXd lagFilter(const Eigen::MatrixXd& x, double T, double dt);
// The gamma kernel of mode tau (paper 001 eq. 2.3) as the simulator realizes it (sim/lag_chain.h).
Eigen::MatrixXd gammaFilter(const Eigen::MatrixXd& x, int n, double tau, double dt);
// Row k = x at k - steps, linearly interpolated; rows before 0 read row 0 (constant history).
Eigen::MatrixXd delayed(const Eigen::MatrixXd& x, double steps);

struct Window {
  long k0 = 0, k1 = 0;  // samples k in [k0, k1) enter the criterion
  long length() const { return k1 - k0; }
};

struct FitSetup {
  ControllerModel model;
  double dt = 1e-3;
  double tau_lo = 0.0, tau_hi = 0.5;  // s
  int ar_max = 10;
  double lag_max = 0.3;  // s
  Window window;
};

struct Fit {
  double tau = 0.0;       // s
  double lag = 0.0;       // s (pd-lag)
  Eigen::VectorXd theta;  // physical gains, one per term
  ArNoise noise;
  double J = std::numeric_limits<double>::infinity();  // sum of squared one-step errors
  bool ok = false;  // false: the normal equations were singular (no excitation)
};

// The joint fit. With `warm`, the delay search starts from it and stays within +-half_width s
// on the first pass (the bootstrap's refits and the held-out refit); without, the whole range.
Fit fitController(const FitSetup& s, const Eigen::MatrixXd& S, const Eigen::VectorXd& mv,
                  const Fit* warm, double half_width);

// The law's output (no noise) at every sample for a fit.
Eigen::VectorXd lawOutput(const FitSetup& s, const Eigen::MatrixXd& S, const Fit& f);

// Asymptotic standard errors of the gains (physical units): sqrt of the diagonal of
// sigma_w^2 (X' X)^-1, X the whitened delayed regressors at the fit (the delay, lag and noise
// model held; the Cramer-Rao bound of the gains given those).
Eigen::VectorXd gainStandardErrors(const FitSetup& s, const Eigen::MatrixXd& S, const Fit& f);

// Profile-likelihood 95 % interval of the delay: gains re-solved at each tau, the noise model
// and the lag held at the fit.
Interval delayProfile(const FitSetup& s, const Eigen::MatrixXd& S, const Eigen::VectorXd& mv,
                      const Fit& f);

}  // namespace balance::sim::identify_detail
