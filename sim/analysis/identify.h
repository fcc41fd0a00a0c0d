#pragma once
// Subject identification: from one trial's samples to the subject's own controller, the
// delayed law of the papers (paper 000 eq. 17-18, 24, 28, 34-35; paper 001 eq. 2.2-2.3;
// paper 003 eq. 3-4):
//   mv_cmd(t) = sum_i P_i q_i(t - tau_s) + D_i q_i'(t - tau_s) [+ A_i q_i''(t - tau_s)] + v(t)
// where q is the PERCEIVED state (what the screen showed, already carrying the imposed
// visual delay), tau_s the subject's own delay and v coloured noise, an AR(p) process
// (sim/analysis/ar_noise.h). Models: `pd`, `pda` (+ acceleration gains, q'' by a backward
// difference of the perceived velocity), `pd-lag` (the law through a first-order lag
// 1/(1 + T s), T estimated: a neuromuscular lag) and `gamma:N` (the distributed delay of
// paper 001 eq. 2.3, tau_s its mode, realized as in the simulator by a chain of N+1 lags).
//
// Why not least squares on the delayed state: in closed loop the perceived state is driven
// by the subject's own past noise. White noise is uncorrelated with q(t - tau_s), coloured
// noise is not (v(t) remembers v(t - tau_s - ...), which moved q), so plain least squares is
// biased, and so is the delay it picks (Forssell & Ljung, Automatica 35 (1999) 1215: the
// direct prediction-error method is consistent in closed loop only with a correct noise
// model). The estimator is that direct method: it minimizes the one-step prediction errors
// w = A(q)(mv_cmd - law) jointly over the gains, the delay and the noise model (maximum
// likelihood for Gaussian w), alternating exact least-squares steps that descend that one
// criterion:
//   1. tau on a 1 ms grid by plain least squares (warm start; a 5 ms grid for gamma:N),
//   2. the AR(p) noise model on the residual, p by BIC,
//   3. tau again on the 1 ms grid (then near the current value) on whitened signals
//      (A(q) applied to mv_cmd and to the perceived state: A(q) w_k is white and
//      independent of the past, whatever the loop did with it), refined below a
//      millisecond by interpolating the perceived state linearly between samples, with the
//      gains solved exactly at every tau, until tau and the criterion settle.
// The perceived state holds the velocities (the plants' states are [q, q']): they are used
// as they are, never differentiated.
//
// Fit quality: VAF of mv_cmd by the law alone and by the one-step predictor, the same on the
// held-out last 20 % after a refit on the first 80 %, log-likelihood, AIC and BIC (the same
// window for every model, so they compare models). A trial that cannot be identified gets a
// quality other than Ok and a one-line reason, and no estimates.
//
// Confidence intervals (95 %): a parametric bootstrap (the closed loop re-simulated through
// sim::Simulation with the fitted controller and the fitted noise, the same plant, visual
// delay, input path and length, then refitted; basic bootstrap interval 2 theta^ - q_97.5,
// 2 theta^ - q_2.5), seeded per replicate and shared among threads: the same result for any
// thread count. Beside it for tau_s, the profile-likelihood interval: every tau whose
// likelihood ratio against tau^ stays within the chi-square(1) 95 % point 3.841 (gains
// re-solved at each tau, the noise model held at its fit).
//
// Pure computation: no clock, no I/O; the samples come in as arrays.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/analysis/ar_noise.h"
#include "sim/simulation.h"
#include "sim/trial_config.h"

namespace balance::sim {

// The estimator's name and version, stored with every result (identifications.method): bump
// it when a change would alter the estimates.
inline constexpr const char* kIdentifyMethod = "identify/1";

enum class ControllerForm { PD, PDA, PDLag, Gamma };

struct ControllerModel {
  ControllerForm form = ControllerForm::PD;
  int gamma_n = 2;  // gamma:N, N >= 1
};

// "pd", "pda", "pd-lag", "gamma:N". Throws SpecError naming the accepted names.
ControllerModel parseControllerModel(std::string_view text);
std::string formatControllerModel(const ControllerModel& m);

// One trial, as recorded: consecutive physics steps from step 0 (sim::StepRecord).
struct TrialSamples {
  std::shared_ptr<const Plant> plant;
  SimulationSpec spec;        // the trial's physics (its model subject, if any, is ignored)
  Eigen::MatrixXd perceived;  // steps x state size: StepRecord::displayed
  Eigen::VectorXd mv_cmd;     // steps: StepRecord::mv_cmd (mv units)
  double fall_time = std::numeric_limits<double>::quiet_NaN();  // s; NaN: did not fall
  // A device trial: mv_cmd holds the subject's own output in mv units, gain * u (u the logged
  // normalized input, the map u -> mv_cmd inverted without its dead zone, which belongs to
  // the plant's side of the loop), and the bootstrap drives its replicates through the
  // device's path, u = law / gain clamped to [-1, 1], then the dead zone and gain
  // (sim/input_path.h). false: mv_cmd is the model subject's command, as logged.
  bool device_input = false;
  long steps() const { return static_cast<long>(mv_cmd.size()); }
};

// Runs a trial with its model subject for `duration` s (or until the plant fails) and records
// it: the synthetic trials of validation, whose truth is known.
TrialSamples recordModelTrial(const ResolvedTrial& trial, double duration);

struct IdentifyOptions {
  ControllerModel model;
  // Gains to fit, by the papers' names (sim/gains.h; scaled aliases such as pphi allowed).
  // Empty: every primary gain of the plant and scheme.
  std::vector<std::string> gains;
  double tau_min = 0.0;  // s, search range of tau_s
  double tau_max = 0.5;  // s
  int ar_max = 10;       // highest AR order tried
  double lag_max = 0.3;  // s, pd-lag: largest lag time constant tried
  double holdout = 0.2;  // fraction of the trial held out at its end
  // A law that explains less of the held-out variance than this is no better than a constant:
  // an input unrelated to what was seen reaches a VAF of a few 1/sqrt(held-out samples) by
  // chance (4e-4 on a 10 s white-noise input), a subject's law 0.3 or more (identify_test).
  double min_holdout_vaf = 0.02;
  double min_duration = 5.0;  // s, shorter trials (or falls before it) are not identified
  int bootstrap = 200;        // replicates (0: no intervals)
  std::uint64_t seed = 1;     // seeds the bootstrap
  int threads = 0;            // 0: every core
  // Called before each phase of the point estimate (the fit, the held-out refit, the delay
  // profile) on the caller's thread, and before each bootstrap replicate on the thread that
  // runs it: a caller that must give way (the console's worker while a trial runs,
  // lab/identify_worker.h) blocks in it.
  // It does not change what is computed.
  std::function<void()> checkpoint;
};

enum class IdentifyQuality {
  Ok,
  TooShort,           // fewer than min_duration seconds of samples
  FellEarly,          // the plant fell before min_duration
  NoExcitation,       // mv_cmd or a perceived signal constant: nothing to fit
  WorseThanConstant,  // the held-out prediction is no better than the mean
  DelayAtBound,       // tau_s at the end of its search range
};
std::string_view qualityName(IdentifyQuality q);  // "ok", "too_short", ...

struct Interval {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

struct GainEstimate {
  std::string name;  // the papers' name (sim/gains.h), "A"+coordinate for pda
  std::string unit;
  double value = 0.0;  // in the name's units (scaled names divided by their scale)
  double se = 0.0;     // asymptotic standard error (delay and noise model held)
  Interval ci;         // bootstrap 95 %
  int coordinate = 0, order = 0;
  double scale = 1.0;  // physical = scale * value
};

struct IdentifyResult {
  IdentifyQuality quality = IdentifyQuality::Ok;
  std::string reason;  // one line when quality != Ok
  ControllerModel model;

  // Estimates (meaningful only when quality == Ok).
  double tau_s = std::numeric_limits<double>::quiet_NaN();      // s, the subject's own delay
  double tau_total = std::numeric_limits<double>::quiet_NaN();  // s, tau_s + visual delay
  Interval tau_ci;                                              // bootstrap 95 %
  Interval tau_profile;                                         // profile likelihood 95 %
  std::vector<GainEstimate> gains;
  std::vector<GainEstimate> aliases;  // the same gains under their other names (pphi, ...)
  double lag = 0.0;                   // s, pd-lag's time constant
  Interval lag_ci;
  ArNoise noise;          // the residual's AR model (innovation variance: mv units^2)
  double noise_sd = 0.0;  // stationary standard deviation of v (mv units)

  // Fit quality.
  double vaf = 0.0;           // 1 - var(mv - law) / var(mv) over the fitted window
  double vaf_one_step = 0.0;  // 1 - var(w) / var(mv)
  double holdout_vaf = 0.0;   // the law refitted on the first part, on the held-out end
  double holdout_vaf_one_step = 0.0;
  double log_likelihood = 0.0, aic = 0.0, bic = 0.0;
  int parameters = 0;         // counted by AIC and BIC
  long samples_fitted = 0;    // L, the window
  int replicates = 0;         // bootstrap replicates refitted
  int replicates_failed = 0;  // fell too early or could not be refitted

  // The fitted law's output (mv units) at every step, the model's prediction of mv_cmd
  // without its noise; NaN before the fitted window (the first tau_max + a few steps).
  Eigen::VectorXd prediction;

  // Every refitted bootstrap replicate (the 95 % region on the chart, the stable fraction).
  struct Draw {
    double tau_s = 0.0;         // s
    std::vector<double> gains;  // in `gains` order and units
    double lag = 0.0;           // s, pd-lag
  };
  std::vector<Draw> draws;
};

// Identifies the subject's controller; throws SpecError for options the plant lacks (unknown
// gain name, bad range). A trial that cannot be identified is a quality, not an exception.
IdentifyResult identify(const TrialSamples& trial, const IdentifyOptions& options);

// The names of the gains identify() fits on this plant and scheme with these options, in the
// order of IdentifyResult::gains, without fitting (a table's columns before its rows are
// computed); throws SpecError as identify() does for a gain name the plant lacks.
std::vector<std::string> identifiedGainNames(const Plant& plant, Actuation actuation,
                                             const IdentifyOptions& options);

}  // namespace balance::sim
