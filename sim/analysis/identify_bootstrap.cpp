#include "sim/analysis/identify_bootstrap.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <thread>

#include "sim/analysis/quantile.h"
#include "sim/lag_chain.h"
#include "sim/rng.h"

namespace balance::sim::identify_detail {

namespace {

// AR noise is run this long before t = 0 so the replicate starts from its stationary law.
constexpr long kNoiseBurnIn = 20000;  // steps
// A replicate's refit searches the delay within this distance of the fitted one.
constexpr double kReplicateHalfWidth = 0.05;  // s

std::uint64_t replicateSeed(std::uint64_t seed, int r) {
  return seed ^ (0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(r + 1));
}

}  // namespace

Eigen::VectorXd fitParams(const Fit& f) {
  Eigen::VectorXd p(f.theta.size() + 2);
  p[0] = f.tau;
  p.segment(1, f.theta.size()) = f.theta;
  p[p.size() - 1] = f.lag;
  return p;
}

TrialSamples simulateReplicate(const TrialSamples& trial, const std::vector<Term>& terms,
                               const FitSetup& s, const Fit& fit, std::uint64_t seed, int r) {
  SimulationSpec spec = trial.spec;
  spec.model.reset();
  Simulation sim(trial.plant, spec);
  const int dof = trial.plant->dof();
  const int g = static_cast<int>(terms.size());
  const long n = trial.steps();
  TrialSamples out;
  out.plant = trial.plant;
  out.spec = trial.spec;
  out.device_input = trial.device_input;
  out.perceived.resize(n, trial.perceived.cols());
  out.mv_cmd.resize(n);

  Rng rng(replicateSeed(seed, r));
  const ArNoise& ar = fit.noise;
  const int p = ar.order();
  const double sw = std::sqrt(ar.innovation_var);
  std::vector<double> v(static_cast<std::size_t>(p), 0.0);  // v_{k-1}, ..., v_{k-p}
  const auto nextNoise = [&] {
    double x = sw * rng.normal();
    for (int i = 0; i < p; ++i) x += ar.a[i] * v[i];
    if (p > 0) {
      std::rotate(v.rbegin(), v.rbegin() + 1, v.rend());
      v[0] = x;
    }
    return x;
  };
  for (long k = 0; k < kNoiseBurnIn; ++k) nextNoise();

  // The controller's signals: base signals (lagged for pd-lag) per step, as the estimator
  // builds them; the gamma kernel as a lag chain stepped alongside.
  Eigen::MatrixXd S(n, g);
  Eigen::RowVectorXd y(trial.perceived.cols()), y_prev(trial.perceived.cols());
  const bool lagged = s.model.form == ControllerForm::PDLag && fit.lag > 0;
  const double c = lagged ? std::exp(-s.dt / fit.lag) : 0.0;
  const bool gamma = s.model.form == ControllerForm::Gamma;
  std::optional<LagChain> chain;
  State s_prev(g);
  const double steps = fit.tau / s.dt;
  const long m = static_cast<long>(std::floor(steps));
  const double f = steps - m;
  const double gain = spec.mapping.gain;

  long k = 0;
  for (; k < n && sim.failure() == nullptr; ++k) {
    y = sim.shownAt(sim.time()).state.transpose();
    if (k == 0) y_prev = y;
    Eigen::RowVectorXd sk(g);
    baseSignalRow(y, y_prev, terms, dof, s.dt, sk);
    y_prev = y;
    if (lagged && k > 0) sk = c * S.row(k - 1) + (1.0 - c) * sk;
    S.row(k) = sk;
    double u = 0.0;
    if (gamma) {
      const State st = sk.transpose();
      if (!chain) {
        chain.emplace(s.model.gamma_n, fit.tau, s.dt, g);
        chain->reset(st);
      } else {
        chain->step(s_prev, st);
      }
      s_prev = st;
      u = chain->output().dot(fit.theta);
    } else {
      const long a = std::max(0L, k - m), b = std::max(0L, k - m - 1);
      u = ((1 - f) * S.row(a) + f * S.row(b)).dot(fit.theta);
    }
    const double mv = u + nextNoise();
    if (trial.device_input && gain != 0.0) {
      // The hand's input, limited to the device's range, then the trial's dead zone and gain.
      const double hand = std::clamp(mv / gain, -1.0, 1.0);
      const StepRecord& rec = sim.step(hand);
      out.perceived.row(k) = rec.displayed.transpose();
      out.mv_cmd[k] = gain * hand;
      continue;
    }
    const StepRecord& rec = sim.stepCommanded(mv, gain != 0.0 ? mv / gain : mv);
    out.perceived.row(k) = rec.displayed.transpose();
    out.mv_cmd[k] = rec.mv_cmd;
  }
  if (k < n) {
    out.perceived.conservativeResize(k, Eigen::NoChange);
    out.mv_cmd.conservativeResize(k);
    out.fall_time = sim.failureTime();
  }
  return out;
}

BootstrapDraws bootstrap(const TrialSamples& trial, const std::vector<Term>& terms,
                         const FitSetup& s, const Fit& fit, const IdentifyOptions& o) {
  const int R = o.bootstrap;
  std::vector<Eigen::VectorXd> draws(static_cast<std::size_t>(R));
  std::vector<char> good(static_cast<std::size_t>(R), 0);
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int r = next++; r < R; r = next++) {
      if (o.checkpoint) o.checkpoint();
      const TrialSamples rep = simulateReplicate(trial, terms, s, fit, o.seed, r);
      FitSetup rs = s;
      rs.window.k1 = rep.steps();
      if (rep.steps() * s.dt < o.min_duration || rs.window.length() < 1000) continue;
      rs.tau_lo = std::max(s.tau_lo, fit.tau - kReplicateHalfWidth);
      rs.tau_hi = std::min(s.tau_hi, fit.tau + kReplicateHalfWidth);
      const Eigen::MatrixXd S = baseSignals(rep.perceived, terms, trial.plant->dof(), s.dt);
      const Fit rf = fitController(rs, S, rep.mv_cmd, &fit, kReplicateHalfWidth);
      if (!rf.ok) continue;
      draws[static_cast<std::size_t>(r)] = fitParams(rf);
      good[static_cast<std::size_t>(r)] = 1;
    }
  };
  int threads = o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, R));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  BootstrapDraws d;
  for (int r = 0; r < R; ++r) {
    if (good[static_cast<std::size_t>(r)]) {
      d.params.push_back(draws[static_cast<std::size_t>(r)]);
    } else {
      ++d.failed;
    }
  }
  return d;
}

Interval basicInterval(const BootstrapDraws& d, int i, double estimate) {
  Interval out;
  const std::size_t n = d.params.size();
  if (n < 10) return out;  // too few replicates for a 95 % interval
  std::vector<double> x;
  x.reserve(n);
  for (const auto& p : d.params) x.push_back(p[i]);
  std::sort(x.begin(), x.end());
  out.lo = 2 * estimate - sortedQuantile(x, 0.975);
  out.hi = 2 * estimate - sortedQuantile(x, 0.025);
  return out;
}

}  // namespace balance::sim::identify_detail
