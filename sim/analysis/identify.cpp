#include "sim/analysis/identify.h"

#include <cmath>
#include <cstdio>

#include "sim/analysis/identify_bootstrap.h"
#include "sim/analysis/identify_fit.h"
#include "sim/enum_names.h"
#include "sim/gains.h"
#include "sim/spec_error.h"

namespace balance::sim {

using identify_detail::Fit;
using identify_detail::FitSetup;
using identify_detail::Term;

namespace {

// The held-out refit starts from the full fit and searches the delay within this distance.
constexpr double kHoldoutHalfWidth = 0.05;  // s
// Fewer samples than this in the fitted window: too short whatever min_duration says.
constexpr long kMinWindow = 1000;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void checkOptions(const IdentifyOptions& o) {
  if (!(o.tau_min >= 0.0) || !(o.tau_max > o.tau_min) || !std::isfinite(o.tau_max)) {
    throw SpecError("delay search range must satisfy 0 <= tau_min < tau_max (finite, s)");
  }
  if (o.ar_max < 0 || o.ar_max > 50) throw SpecError("AR order limit must be in 0..50");
  if (!(o.lag_max > 0.0) || !std::isfinite(o.lag_max)) throw SpecError("lag_max must be > 0 s");
  if (!(o.holdout > 0.0 && o.holdout <= 0.5)) throw SpecError("holdout must be in (0, 0.5]");
  if (!(o.min_holdout_vaf >= 0.0 && o.min_holdout_vaf < 1.0))
    throw SpecError("min_holdout_vaf must be in [0, 1)");
  if (!(o.min_duration >= 0.0)) throw SpecError("min_duration must be >= 0 s");
  if (o.bootstrap < 0) throw SpecError("bootstrap replicates must be >= 0");
}

double variance(const Eigen::VectorXd& x) {
  return x.size() > 1 ? (x.array() - x.mean()).square().sum() / static_cast<double>(x.size()) : 0;
}

// VAF of `pred` for `y` over [k0, k1): 1 - var(y - pred) / var(y).
double vaf(const Eigen::VectorXd& y, const Eigen::VectorXd& pred, long k0, long k1) {
  const Eigen::VectorXd e = y.segment(k0, k1 - k0) - pred.segment(k0, k1 - k0);
  return 1.0 - variance(e) / variance(Eigen::VectorXd(y.segment(k0, k1 - k0)));
}

// The one-step predictor's VAF over [k0, k1): the innovations A(q)(y - law).
double vafOneStep(const Eigen::VectorXd& y, const Eigen::VectorXd& law, const ArNoise& ar, long k0,
                  long k1) {
  const Eigen::VectorXd w = whiten(ar, Eigen::VectorXd(y - law));
  const Eigen::VectorXd seg = y.segment(k0, k1 - k0);
  return 1.0 - w.segment(k0, k1 - k0).squaredNorm() / static_cast<double>(k1 - k0) / variance(seg);
}

IdentifyResult notIdentified(IdentifyResult r, IdentifyQuality q, std::string reason) {
  r.quality = q;
  r.reason = std::move(reason);
  return r;
}

// Clears every estimate: a trial that cannot be identified reports no numbers that look like
// ones (the fit-quality figures, which say why, stay).
IdentifyResult withoutEstimates(IdentifyResult r, IdentifyQuality q, std::string reason) {
  const IdentifyResult blank;
  r.tau_s = blank.tau_s;
  r.tau_total = blank.tau_total;
  r.tau_ci = r.tau_profile = r.lag_ci = Interval{};
  r.gains.clear();
  r.aliases.clear();
  r.lag = 0.0;
  r.noise = ArNoise{};
  r.noise_sd = 0.0;
  r.prediction = Eigen::VectorXd();
  return notIdentified(std::move(r), q, std::move(reason));
}

}  // namespace

std::string_view qualityName(IdentifyQuality q) {
  static constexpr std::string_view kNames[] = {
      "ok", "too_short", "fell_early", "no_excitation", "worse_than_constant", "delay_at_bound"};
  return enumName(q, kNames);
}

TrialSamples recordModelTrial(const ResolvedTrial& trial, double duration) {
  Simulation s(trial.plant, trial.spec);
  const auto steps = static_cast<long>(std::llround(duration / trial.spec.dt));
  TrialSamples out;
  out.plant = trial.plant;
  out.spec = trial.spec;
  out.perceived.resize(steps, trial.plant->stateSize());
  out.mv_cmd.resize(steps);
  long k = 0;
  for (; k < steps && s.failure() == nullptr; ++k) {
    const StepRecord& r = s.stepModel();
    out.perceived.row(k) = r.displayed.transpose();
    out.mv_cmd[k] = r.mv_cmd;
  }
  if (s.failure() != nullptr) {
    out.perceived.conservativeResize(k, Eigen::NoChange);
    out.mv_cmd.conservativeResize(k);
    out.fall_time = s.failureTime();
  }
  return out;
}

std::vector<std::string> identifiedGainNames(const Plant& plant, Actuation actuation,
                                             const IdentifyOptions& o) {
  std::vector<std::string> names;
  for (const Term& t : identify_detail::resolveTerms(plant, actuation, o)) names.push_back(t.name);
  return names;
}

IdentifyResult identify(const TrialSamples& trial, const IdentifyOptions& o) {
  checkOptions(o);
  if (!trial.plant) throw SpecError("identification needs the trial's plant");
  const Plant& plant = *trial.plant;
  const std::vector<Term> terms = identify_detail::resolveTerms(plant, trial.spec.actuation, o);
  const long n = trial.steps();
  if (trial.perceived.rows() != n || trial.perceived.cols() != plant.stateSize()) {
    throw SpecError("perceived states must be " + std::to_string(n) + " x " +
                    std::to_string(plant.stateSize()) + " (steps x state size)");
  }
  const double dt = trial.spec.dt;
  IdentifyResult r;
  r.model = o.model;

  // What cannot be identified, cheapest first.
  if (std::isfinite(trial.fall_time) && trial.fall_time < o.min_duration) {
    return notIdentified(r, IdentifyQuality::FellEarly,
                         "the plant fell at " + fmt("%.2f", trial.fall_time) + " s, before " +
                             fmt("%g", o.min_duration) + " s of balancing to identify from");
  }
  FitSetup s;
  s.model = o.model;
  s.dt = dt;
  s.tau_lo = o.tau_min;
  s.tau_hi = o.tau_max;
  s.ar_max = o.ar_max;
  s.lag_max = o.lag_max;
  // The first samples only feed the delays and the noise filter of the later ones.
  s.window.k0 = static_cast<long>(std::ceil(o.tau_max / dt)) + 2 + o.ar_max;
  s.window.k1 = n;
  if (n * dt < o.min_duration || s.window.length() < kMinWindow) {
    return notIdentified(r, IdentifyQuality::TooShort,
                         fmt("%.2f", n * dt) + " s of samples; identification needs at least " +
                             fmt("%g", o.min_duration) + " s");
  }
  for (long k = 0; k < n; ++k) {
    if (!std::isfinite(trial.mv_cmd[k]) || !trial.perceived.row(k).allFinite()) {
      throw SpecError("sample " + std::to_string(k) + " is not finite");
    }
  }
  const Eigen::MatrixXd S = identify_detail::baseSignals(trial.perceived, terms, plant.dof(), dt);
  const Eigen::VectorXd& mv = trial.mv_cmd;
  const long k0 = s.window.k0;
  const long L = s.window.length();
  if (variance(Eigen::VectorXd(mv.segment(k0, L))) <= 0.0) {
    return notIdentified(r, IdentifyQuality::NoExcitation,
                         "mv_cmd is constant: the subject did not act");
  }
  for (std::size_t j = 0; j < terms.size(); ++j) {
    if (variance(Eigen::VectorXd(S.col(static_cast<long>(j)).segment(k0, L))) <= 0.0) {
      return notIdentified(r, IdentifyQuality::NoExcitation,
                           "the perceived signal of gain " + terms[j].name +
                               " is constant: nothing to identify it from");
    }
  }

  // A caller that must give way (the console's worker while a trial runs) may wait at each
  // phase: the point fit, the held-out refit, the delay profile, each bootstrap replicate.
  const auto checkpoint = [&o] {
    if (o.checkpoint) o.checkpoint();
  };
  checkpoint();
  const Fit fit = identify_detail::fitController(s, S, mv, nullptr, 0.0);
  if (!fit.ok) {
    return notIdentified(r, IdentifyQuality::NoExcitation,
                         "the perceived signals do not separate the gains (singular normal "
                         "equations)");
  }
  r.tau_s = fit.tau;
  r.tau_total = fit.tau + trial.spec.visual_delay;
  r.lag = fit.lag;
  r.noise = fit.noise;
  r.noise_sd = std::sqrt(stationaryVariance(fit.noise));
  const Eigen::VectorXd se = identify_detail::gainStandardErrors(s, S, fit);
  for (std::size_t j = 0; j < terms.size(); ++j) {
    const Term& t = terms[j];
    const auto i = static_cast<long>(j);
    r.gains.push_back({t.name,
                       t.unit,
                       fit.theta[i] / t.scale,
                       se[i] / t.scale,
                       {},
                       t.coordinate,
                       t.order,
                       t.scale});
  }

  // Fit quality over the window, then on the held-out end after a refit without it.
  const Eigen::VectorXd law = identify_detail::lawOutput(s, S, fit);
  r.samples_fitted = L;
  r.prediction = law;
  r.prediction.head(k0).setConstant(std::numeric_limits<double>::quiet_NaN());
  r.vaf = vaf(mv, law, k0, n);
  r.vaf_one_step =
      1.0 - fit.J / static_cast<double>(L) / variance(Eigen::VectorXd(mv.segment(k0, L)));
  r.parameters = static_cast<int>(terms.size()) + 1 + fit.noise.order() + 1 +
                 (o.model.form == ControllerForm::PDLag ? 1 : 0);
  const double sigma2 = fit.J / static_cast<double>(L);
  r.log_likelihood = -0.5 * static_cast<double>(L) * (std::log(2.0 * M_PI * sigma2) + 1.0);
  r.aic = 2.0 * r.parameters - 2.0 * r.log_likelihood;
  r.bic = r.parameters * std::log(static_cast<double>(L)) - 2.0 * r.log_likelihood;

  checkpoint();
  FitSetup head = s;
  head.window.k1 = n - static_cast<long>(std::llround(o.holdout * static_cast<double>(n)));
  if (head.window.length() >= kMinWindow) {
    const Fit hf = identify_detail::fitController(head, S, mv, &fit, kHoldoutHalfWidth);
    if (hf.ok) {
      const Eigen::VectorXd hl = identify_detail::lawOutput(head, S, hf);
      r.holdout_vaf = vaf(mv, hl, head.window.k1, n);
      r.holdout_vaf_one_step = vafOneStep(mv, hl, hf.noise, head.window.k1, n);
    }
  }
  if (!(r.holdout_vaf > o.min_holdout_vaf)) {
    return withoutEstimates(
        r, IdentifyQuality::WorseThanConstant,
        "the fitted law predicts the held-out last " + fmt("%.0f", 100 * o.holdout) +
            " % of the trial no better than a constant (VAF " + fmt("%.1f", 100 * r.holdout_vaf) +
            " %, below the " + fmt("%g", 100 * o.min_holdout_vaf) + " % a law must explain)");
  }
  const double edge = 0.5 * dt;
  if (fit.tau >= o.tau_max - edge || (o.tau_min > 0.0 && fit.tau <= o.tau_min + edge)) {
    return withoutEstimates(r, IdentifyQuality::DelayAtBound,
                            "the delay estimate " + fmt("%.4f", fit.tau) +
                                " s sits at the end of its search range [" + fmt("%g", o.tau_min) +
                                ", " + fmt("%g", o.tau_max) +
                                "] s: widen the range, or the trial is not a delayed law");
  }

  checkpoint();
  r.tau_profile = identify_detail::delayProfile(s, S, mv, fit);
  if (o.bootstrap > 0) {
    const identify_detail::BootstrapDraws d = identify_detail::bootstrap(trial, terms, s, fit, o);
    r.replicates = static_cast<int>(d.params.size());
    r.replicates_failed = d.failed;
    r.tau_ci = identify_detail::basicInterval(d, 0, fit.tau);
    for (std::size_t j = 0; j < terms.size(); ++j) {
      const Interval ci = identify_detail::basicInterval(d, static_cast<int>(j) + 1,
                                                         fit.theta[static_cast<long>(j)]);
      r.gains[j].ci = {ci.lo / terms[j].scale, ci.hi / terms[j].scale};
    }
    if (o.model.form == ControllerForm::PDLag) {
      r.lag_ci = identify_detail::basicInterval(d, static_cast<int>(terms.size()) + 1, fit.lag);
    }
    for (const Eigen::VectorXd& p : d.params) {
      IdentifyResult::Draw draw;
      draw.tau_s = p[0];
      for (std::size_t j = 0; j < terms.size(); ++j)
        draw.gains.push_back(p[static_cast<long>(j) + 1] / terms[j].scale);
      draw.lag = p[p.size() - 1];
      r.draws.push_back(std::move(draw));
    }
  }

  // The same gains under their other names (the reaction wheel's scaled pphi, ...).
  for (const GainInfo& info : gainTable(plant, trial.spec.actuation)) {
    for (const GainEstimate& g : r.gains) {
      if (info.coordinate != g.coordinate || info.order != g.order || info.name == g.name) continue;
      const double k = g.scale / info.scale;
      GainEstimate a{info.name,    info.unit, g.value * k, g.se * k, {g.ci.lo * k, g.ci.hi * k},
                     g.coordinate, g.order,   info.scale};
      r.aliases.push_back(a);
    }
  }
  return r;
}

}  // namespace balance::sim
