#include "lab/one_trial_protocol.h"

namespace balance::lab {

protocols::Protocol oneTrialProtocol(const sim::TrialConfig& trial, const std::string& study) {
  protocols::TrialSpec spec;
  spec.config = trial;
  // The config's model subject (its gains, possibly the presets') is what --input model plays.
  spec.model_declared = trial.model_subject;
  spec.success.mode = protocols::SuccessCriterion::Mode::Survive;
  spec.timing.countdown = 0;
  spec.timing.feedback = kOneTrialFeedbackSeconds;
  spec.timing.rest = 0;
  protocols::Condition c;
  c.name = "trial";
  c.spec = spec;
  c.overrides_json = "{}";
  protocols::Block b;
  b.name = "window";
  b.repetitions = 1;
  b.repeat_aborted = true;
  b.conditions.push_back(std::move(c));
  protocols::Protocol p;
  p.study.name = study;
  p.study.version = "1";
  p.defaults = spec;
  p.blocks.push_back(std::move(b));
  return p;
}

}  // namespace balance::lab
