#pragma once
// Two pictures of a session for its report (app/cmd_report.cpp): each trial's survival time
// against the condition parameter (successes and failures marked apart), and a staircase's
// track (the level of each trial in order, successes filled, failures hollow-looking in red,
// reversals ringed).

#include <string>
#include <vector>

#include "figures/figure.h"

namespace balance::figures {

struct TrialMark {
  double x = 0.0;  // the parameter (survival) or the trial's number in the block (track)
  double y = 0.0;  // survival time [s] (survival) or the level (track)
  bool success = false;
  bool reversal = false;  // track only
};

Figure survivalFigure(const std::string& title, const std::string& x_label,
                      const std::vector<TrialMark>& trials, double duration, int width = 900,
                      int height = 560);

Figure staircaseTrackFigure(const std::string& title, const std::string& y_label,
                            const std::vector<TrialMark>& trials, double estimate, int width = 900,
                            int height = 480);

}  // namespace balance::figures
