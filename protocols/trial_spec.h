#pragma once
// One trial as a protocol describes it: the physics (sim::TrialConfig) plus what protocols/
// adds around it: when the trial counts as a success, how long the countdown, the feedback
// and the rest last, how the initial state is randomised, and which device the subject uses.
// A protocol's [defaults] is a TrialSpec; each condition is the defaults with its overrides.

#include <cstdint>
#include <string>

#include "sim/trial_config.h"

namespace balance::protocols {

// When a trial that has not fallen counts as a success.
//   survive: the plant did not fail before the trial's duration ran out ("upright for 30 s");
//            reaching the duration is then `succeeded`.
//   hold:    every listed state component stayed within its bound, |s_i| <= within_i,
//            without a break for `hold` seconds ("ball within 5 cm of centre for 3 s"); the
//            trial ends `succeeded` at that moment, or `timed_out` at its duration.
struct SuccessCriterion {
  enum class Mode { Survive, Hold };
  Mode mode = Mode::Survive;
  double hold = 0.0;        // s, Hold only: > 0
  sim::NamedValues within;  // Hold only: state name -> bound (the state's unit, m or rad)
};

// Lengths of the trial's timed phases (sim/ has no clock; these are session time).
struct TrialTiming {
  double countdown = 3.0;  // s, shown before the plant starts moving
  double feedback = 2.0;   // s, outcome shown after the trial
  double rest = 2.0;       // s, blank pause before the next trial
};

struct TrialSpec {
  // The physics. model_subject and seed are set per trial when a session runs
  // (trialConfigFor); config.initial is the nominal initial state, before jitter.
  sim::TrialConfig config;
  // The actuation scheme by name ("torque", "angle", ...): its meaning depends on the plant,
  // which a condition may change, so it is resolved into config.actuation by
  // finalizeTrialSpec (protocols/trial_keys.h). Empty: the plant's only scheme.
  std::string actuation;
  bool model_declared = false;      // the protocol gave model.gains (the model subject can play)
  sim::NamedValues initial_jitter;  // state name -> half-width w: initial += U(-w, w), seeded
  SuccessCriterion success;
  TrialTiming timing;
  std::string input_device = "any";  // for the GUI: any, joystick, mouse, keyboard
};

// The physics of one trial: the spec's config with the trial's seed (which also seeds the
// model subject's noise) and the initial state jittered by a generator seeded from it, so
// the returned config alone reproduces the trial.
sim::TrialConfig trialConfigFor(const TrialSpec& spec, std::uint64_t seed, bool model_subject);

std::string successModeName(SuccessCriterion::Mode m);

}  // namespace balance::protocols
