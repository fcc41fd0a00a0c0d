#include "app/subject_fit.h"

#include "app/analyze_commands.h"
#include "app/cli_util.h"

namespace balance::app {

SubjectInterval parseSubjectInterval(const std::string& text) {
  if (text == "auto") return SubjectInterval::Auto;
  if (text == "bayes") return SubjectInterval::Bayes;
  if (text == "bootstrap") return SubjectInterval::Bootstrap;
  throw UsageError("--interval", quoteCut(text) + ": give auto, bayes or bootstrap");
}

SubjectFit fitSubject(const SubjectData& d, sim::PsychometricOptions o,
                      const std::string& direction, const sim::PsychometricBootstrapOptions& b,
                      SubjectInterval interval) {
  SubjectFit out;
  out.levels = sim::poolLevels(binaryTrials(d));
  const std::vector<sim::StimulusLevel>& levels = out.levels;
  if (levels.size() < 2) {
    throw UsageError("--parameter",
                     d.parameter + " never varied in the " + std::to_string(d.trials.size()) +
                         " trials of subject " + quoteCut(d.subject) + " (always " +
                         formatNumber(levels.front().x) + " " + d.unit + "): nothing to fit");
  }
  if (o.model == sim::PsychometricModel::Weibull && levels.front().x < 0.0) {
    throw UsageError("--model", "the Weibull needs " + d.parameter + " >= 0 (" +
                                    formatNumber(levels.front().x) + " " + d.unit +
                                    " occurs): use --model logistic");
  }
  if (direction == "auto") {
    o.decreasing = true;
    const sim::PsychometricFit dec = sim::fitPsychometric(levels, o);
    o.decreasing = false;
    const sim::PsychometricFit inc = sim::fitPsychometric(levels, o);
    o.decreasing = dec.log_likelihood >= inc.log_likelihood;
    out.fit = o.decreasing ? dec : inc;
    out.direction_chosen = true;
  } else {
    o.decreasing = direction == "decreasing";
    out.fit = sim::fitPsychometric(levels, o);
  }
  out.options = o;
  out.boot = sim::bootstrapPsychometric(levels, o, out.fit, b);
  out.interval_chosen = interval == SubjectInterval::Auto;
  if (out.interval_chosen)
    interval = d.staircase_trials > 0 ? SubjectInterval::Bayes : SubjectInterval::Bootstrap;
  out.interval = interval;
  const std::string why =
      out.interval_chosen
          ? (d.staircase_trials > 0 ? " (chosen: staircase data)" : " (chosen: no staircase data)")
          : "";
  if (interval == SubjectInterval::Bayes) {
    out.posterior = sim::posteriorPsychometric(levels, o);
    out.threshold50_ci = out.posterior.threshold50_ci;
    out.threshold75_ci = out.posterior.threshold75_ci;
    out.width_ci = out.posterior.width_ci;
    out.interval_note =
        "95 % credible intervals of the grid posterior, psignifit 4's default priors" + why;
  } else {
    out.threshold50_ci = out.boot.threshold50;
    out.threshold75_ci = out.boot.threshold75;
    out.width_ci = out.boot.width;
    out.interval_note = "95 % parametric bootstrap, " + std::to_string(out.boot.replicates) +
                        " replicates, seed " + std::to_string(out.boot.seed) + why;
  }
  return out;
}

figures::PsychometricPicture subjectPicture(const SubjectData& d, const SubjectFit& f) {
  figures::PsychometricPicture p;
  p.title = "subject " + d.subject + ": " +
            std::string(sim::psychometricModelName(f.options.model)) + " fit, 50 % threshold " +
            formatNumber(f.fit.threshold50, 3) + (d.unit.empty() ? "" : " " + d.unit);
  p.x_label = d.parameter + (d.unit.empty() ? "" : " [" + d.unit + "]");
  p.levels = f.levels;
  p.fit = f.fit;
  p.threshold50 = f.threshold50_ci;
  for (const auto& s : d.staircases) {
    if (s.estimate) p.staircase_estimates.push_back(*s.estimate);
  }
  p.note = std::to_string(f.fit.trials) + " trials at " + std::to_string(f.fit.levels) +
           " levels; interval: " +
           (f.interval == SubjectInterval::Bayes
                ? std::string("95 % posterior credible interval")
                : std::to_string(f.boot.replicates) + " bootstrap replicates, seed " +
                      std::to_string(f.boot.seed));
  return p;
}

}  // namespace balance::app
