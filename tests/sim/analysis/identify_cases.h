#pragma once
// The synthetic trials of identification's validation, with their known truth: shared by the
// unit tests (tests/sim/analysis/identify_test.cpp, a few seeds) and the validation table
// (tests/bench/identify_validation.cpp, hundreds). Gains are the model subject's physical
// gains; the delays are the subject's own (the visual delay is added on top).

#include <string>
#include <utility>
#include <vector>

#include "sim/analysis/identify.h"
#include "sim/trial_config.h"

namespace balance::sim::testing {

struct IdentifyCase {
  std::string name;
  TrialConfig truth;        // the model subject's trial (its seed is set per trial)
  IdentifyOptions options;  // the estimator's model and gains
  NamedValues gains;        // the true gains, by the names fitted
  double tau = 0.0;         // s, the true tau_s
};

inline TrialConfig stickTrial(double duration) {
  TrialConfig c;
  c.plant = PlantKind::StickCart;
  c.params = {{"l", 1.0}};
  c.actuation = Actuation::Effort;
  c.duration = duration;
  // Loop delay 0.0807 s, 0.44 of the critical sqrt(l/3g) = 0.184 s (paper 001 eq. 5.1); the
  // gains near the middle of the stable (P, D) region there (P in (0.98, 1.9) N/rad).
  c.visual_delay = 0.02;
  c.reaction_delay = 0.0607;  // fractional: exercises the sub-millisecond refinement
  c.gains = {{"P", 1.5}, {"D", 0.22}};
  c.motor_noise = 0.02;  // N
  c.noise_tau = 0.1;
  return c;
}

inline IdentifyCase stickCase(double duration) {
  IdentifyCase k;
  k.name = "stick l=1 m, force, " + std::to_string(static_cast<int>(duration)) + " s";
  k.truth = stickTrial(duration);
  k.options.gains = {"P", "D"};
  k.gains = k.truth.gains;
  k.tau = k.truth.reaction_delay;
  return k;
}

// A model subject under effort control (torque, force) with coloured motor noise (0.1 s):
// every gain it uses is fitted, by its name.
inline IdentifyCase effortCase(const std::string& name, PlantKind plant, double duration,
                               double visual_delay, double reaction_delay, NamedValues gains,
                               double motor_noise) {
  IdentifyCase k;
  k.name = name + ", " + std::to_string(static_cast<int>(duration)) + " s";
  TrialConfig& c = k.truth;
  c.plant = plant;
  c.actuation = Actuation::Effort;
  c.duration = duration;
  c.visual_delay = visual_delay;
  c.reaction_delay = reaction_delay;
  c.gains = std::move(gains);
  c.motor_noise = motor_noise;
  c.noise_tau = 0.1;
  for (const auto& [gain, value] : c.gains) k.options.gains.push_back(gain);
  k.gains = c.gains;
  k.tau = c.reaction_delay;
  return k;
}

// Model 1.4.2 (ball and beam under torque), the four gains of the README's example; noise N m.
inline IdentifyCase model142Case(double duration) {
  return effortCase("model 1.4.2, four gains", PlantKind::BallBeam, duration, 0.02, 0.0604,
                    {{"Px", -12.1845}, {"Dx", -3.86346}, {"Ppsi", 16.3059}, {"Dpsi", 4.41983}},
                    0.3);
}

// The reaction wheel with paper 003's experimental gains (tau = 0.04 s; scaled names).
inline IdentifyCase wheelCase(double duration) {
  return effortCase("reaction wheel, paper 003 gains", PlantKind::ReactionWheel, duration, 0.0,
                    0.0403, {{"pphi", 79.3}, {"dphi", 12.96}, {"dpsi", 0.2}}, 0.005);
}

inline IdentifyCase slowNoiseCase(double duration) {
  IdentifyCase k = stickCase(duration);
  k.name = "stick, 0.3 s noise, " + std::to_string(static_cast<int>(duration)) + " s";
  k.truth.noise_tau = 0.3;
  return k;
}

// An unmodelled 50 ms output lag, fitted by `pd-lag` (or, to show the bias, by `pd`).
inline IdentifyCase lagCase(double duration, ControllerForm form) {
  IdentifyCase k = stickCase(duration);
  // The lag costs phase like ~50 ms more delay: a shorter own delay keeps the loop stable.
  k.truth.reaction_delay = 0.0207;
  k.tau = k.truth.reaction_delay;
  k.truth.output_lag = 0.05;
  k.options.model.form = form;
  k.name = std::string("stick, 50 ms output lag, fitted by ") +
           (form == ControllerForm::PDLag ? "pd-lag" : "pd") + ", " +
           std::to_string(static_cast<int>(duration)) + " s";
  return k;
}

// Paper 001's distributed delay (gamma:2, tau its mode).
inline IdentifyCase gammaCase(double duration) {
  IdentifyCase k = stickCase(duration);
  k.truth.kernel = {DelayKernel::Kind::Gamma, 2};
  k.truth.reaction_delay = 0.0403;  // the mode; the mean delay is 1.5 x that
  k.options.model = {ControllerForm::Gamma, 2};
  k.tau = k.truth.reaction_delay;
  k.name = "stick, gamma:2 kernel, " + std::to_string(static_cast<int>(duration)) + " s";
  return k;
}

// One synthetic trial of a case.
inline TrialSamples caseTrial(const IdentifyCase& k, std::uint64_t seed) {
  TrialConfig c = k.truth;
  c.seed = seed;
  return recordModelTrial(resolve(c), c.duration);
}

// The fitted value of a gain by name (NaN if absent).
inline double fitted(const IdentifyResult& r, const std::string& name) {
  for (const auto& g : r.gains) {
    if (g.name == name) return g.value;
  }
  return std::numeric_limits<double>::quiet_NaN();
}
inline const GainEstimate* fittedGain(const IdentifyResult& r, const std::string& name) {
  for (const auto& g : r.gains) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

}  // namespace balance::sim::testing
