#pragma once
// The reaction-time distribution (`balancelab report`): a histogram of the valid RTs as a
// density (bars of 20 ms, outlined), with the fitted ex-Gaussian density over it and the
// median as a vertical line.

#include <string>
#include <vector>

#include "figures/figure.h"
#include "sim/analysis/ex_gaussian.h"

namespace balance::figures {

struct RtPicture {
  std::string title;
  std::vector<double> rts;  // s
  sim::RtSummary summary;
  double bin = 0.02;  // s
};

Figure rtHistogramFigure(const RtPicture& p, int width = 900, int height = 560);

}  // namespace balance::figures
