#pragma once
// A subject's psychometric fit from their trials (app/subject_trials.h): the levels pooled,
// the direction given or chosen (the more likely of the two), the fit, its 95 % intervals by
// the method chosen (the grid posterior, sim/analysis/psychometric_posterior.h, or the
// parametric bootstrap, psychometric_bootstrap.h), and its picture. What `analyze subject`
// prints and `report` shows.

#include <string>
#include <vector>

#include "app/subject_trials.h"
#include "figures/psychometric_figure.h"
#include "sim/analysis/psychometric.h"
#include "sim/analysis/psychometric_bootstrap.h"
#include "sim/analysis/psychometric_posterior.h"

namespace balance::app {

// How the 95 % intervals of the thresholds and the width are made. Auto: Bayes when the data
// hold staircase trials (the bootstrap, holding the staircase's levels fixed, covers the truth
// too rarely there: docs/analysis.md, "Validation"), else the bootstrap.
enum class SubjectInterval { Auto, Bayes, Bootstrap };

// "auto", "bayes", "bootstrap"; else UsageError (--interval).
SubjectInterval parseSubjectInterval(const std::string& text);

struct SubjectFit {
  std::vector<sim::StimulusLevel> levels;
  sim::PsychometricOptions options;  // with the direction used
  bool direction_chosen = false;     // by likelihood (--direction auto)
  sim::PsychometricFit fit;          // maximum likelihood: the curve and its thresholds
  sim::PsychometricBootstrap boot;   // replicates 0 when none were asked for
  SubjectInterval interval = SubjectInterval::Bootstrap;  // the method used (never Auto)
  bool interval_chosen = false;                           // by Auto
  sim::PsychometricPosterior posterior;                   // when interval is Bayes
  // The intervals of the method used, and a line saying which it is.
  sim::PsychometricInterval threshold50_ci, threshold75_ci, width_ci;
  std::string interval_note;
};

// direction: "auto", "increasing" or "decreasing" (checked by the caller). Throws UsageError
// (--parameter) for a parameter that never varied, (--model) for a Weibull on negative x.
SubjectFit fitSubject(const SubjectData& d, sim::PsychometricOptions o,
                      const std::string& direction, const sim::PsychometricBootstrapOptions& b,
                      SubjectInterval interval = SubjectInterval::Auto);

figures::PsychometricPicture subjectPicture(const SubjectData& d, const SubjectFit& f);

}  // namespace balance::app
