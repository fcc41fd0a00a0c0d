#pragma once
// The picture of a psychometric fit (`balancelab analyze subject --png`): the proportion of
// successes at each level with its 95 % binomial interval (Wilson's score interval, which
// stays within [0, 1] at 0 or n successes), the fitted P(x), the 50 % threshold (of F) as a
// vertical line with its bootstrap interval drawn as a bar at the threshold's height, and the
// staircases' own estimates as dashed vertical lines.

#include <string>
#include <vector>

#include "figures/figure.h"
#include "sim/analysis/psychometric.h"
#include "sim/analysis/psychometric_bootstrap.h"

namespace balance::figures {

struct PsychometricPicture {
  std::string title;
  std::string x_label;  // "visual_delay [s]"
  std::vector<sim::StimulusLevel> levels;
  sim::PsychometricFit fit;
  sim::PsychometricInterval threshold50;  // NaN: no interval drawn
  std::vector<double> staircase_estimates;
  std::string note;
};

// Wilson's 95 % score interval of k successes in n.
sim::PsychometricInterval wilsonInterval(int k, int n);

Figure psychometricFigure(const PsychometricPicture& p, int width = 900, int height = 640);

}  // namespace balance::figures
