#include "protocols/staircase.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <regex>

namespace balance::protocols {

bool parseStaircaseRule(const std::string& text, int& down, int& up) {
  static const std::regex re(R"(^\s*(\d+)-(down|up)\s*/\s*(\d+)-(down|up)\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, re) || m[2] == m[4]) return false;
  const int a = std::stoi(m[1]), b = std::stoi(m[3]);
  if (a < 1 || a > 10 || b < 1 || b > 10) return false;
  down = m[2] == "down" ? a : b;
  up = m[2] == "up" ? a : b;
  return true;
}

std::string staircaseRuleName(const StaircaseSpec& s) {
  return std::to_string(s.down) + "-down/" + std::to_string(s.up) + "-up";
}

Staircase::Staircase(StaircaseSpec spec)
    : spec_(std::move(spec)), level_(std::clamp(spec_.start, spec_.min, spec_.max)) {}

bool Staircase::done() const {
  const int trials = static_cast<int>(history_.size());
  const int revs = static_cast<int>(reversal_levels_.size());
  return (spec_.stop_reversals > 0 && revs >= spec_.stop_reversals) ||
         (spec_.max_trials > 0 && trials >= spec_.max_trials);
}

double Staircase::currentStep() const {
  if (spec_.steps.empty()) return 0.0;
  const std::size_t k = std::min(reversal_levels_.size(), spec_.steps.size() - 1);
  return spec_.steps[k];
}

void Staircase::record(bool success) {
  Trial t{level_, success, 0, false};
  if (success) {
    failures_ = 0;
    ++successes_;
    if (successes_ >= spec_.down) t.step_direction = +1;
  } else {
    successes_ = 0;
    ++failures_;
    if (failures_ >= spec_.up) t.step_direction = -1;
  }
  if (t.step_direction != 0) {
    successes_ = failures_ = 0;
    if (last_direction_ != 0 && t.step_direction != last_direction_) {
      t.reversal = true;
      reversal_levels_.push_back(level_);
    }
    last_direction_ = t.step_direction;
    // currentStep() already counts a reversal made by this very step.
    const double signed_step = (spec_.harder_increases ? 1.0 : -1.0) * t.step_direction;
    level_ = std::clamp(level_ + signed_step * currentStep(), spec_.min, spec_.max);
  }
  history_.push_back(t);
}

double Staircase::estimate() const {
  const auto k = static_cast<std::size_t>(std::max(spec_.estimate_last, 1));
  if (reversal_levels_.size() < k) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (std::size_t i = reversal_levels_.size() - k; i < reversal_levels_.size(); ++i) {
    sum += reversal_levels_[i];
  }
  return sum / static_cast<double>(k);
}

}  // namespace balance::protocols
