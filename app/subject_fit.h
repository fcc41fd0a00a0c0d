#pragma once
// A subject's psychometric fit from their trials (app/subject_trials.h): the levels pooled,
// the direction given or chosen (the more likely of the two), the fit and its bootstrap
// (sim/analysis/psychometric.h, psychometric_bootstrap.h), and its picture. What
// `analyze subject` prints and `report` shows.

#include <string>
#include <vector>

#include "app/subject_trials.h"
#include "figures/psychometric_figure.h"
#include "sim/analysis/psychometric.h"
#include "sim/analysis/psychometric_bootstrap.h"

namespace balance::app {

struct SubjectFit {
  std::vector<sim::StimulusLevel> levels;
  sim::PsychometricOptions options;  // with the direction used
  bool direction_chosen = false;     // by likelihood (--direction auto)
  sim::PsychometricFit fit;
  sim::PsychometricBootstrap boot;
};

// direction: "auto", "increasing" or "decreasing" (checked by the caller). Throws UsageError
// (--parameter) for a parameter that never varied, (--model) for a Weibull on negative x.
SubjectFit fitSubject(const SubjectData& d, sim::PsychometricOptions o,
                      const std::string& direction, const sim::PsychometricBootstrapOptions& b);

figures::PsychometricPicture subjectPicture(const SubjectData& d, const SubjectFit& f);

}  // namespace balance::app
