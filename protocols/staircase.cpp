#include "protocols/staircase.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace balance::protocols {

namespace {

// "  N-down  " or "M-up": a count from 1 to 10 and a direction. (Hand-written: std::regex
// trips GCC 12's -Wmaybe-uninitialized under the sanitizers.)
bool parseRulePart(std::string_view part, int& count, bool& down) {
  const auto trim = [](std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
  };
  part = trim(part);
  const auto dash = part.find('-');
  if (dash == std::string_view::npos || dash == 0 || dash > 2) return false;
  const std::string_view digits = part.substr(0, dash);
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  count = digits.size() == 1 ? digits[0] - '0' : 10 * (digits[0] - '0') + (digits[1] - '0');
  const std::string_view word = part.substr(dash + 1);
  if (word != "down" && word != "up") return false;
  down = word == "down";
  return count >= 1 && count <= 10;
}

}  // namespace

bool parseStaircaseRule(const std::string& text, int& down, int& up) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  int a = 0, b = 0;
  bool a_down = false, b_down = false;
  if (!parseRulePart(std::string_view(text).substr(0, slash), a, a_down) ||
      !parseRulePart(std::string_view(text).substr(slash + 1), b, b_down) || a_down == b_down) {
    return false;
  }
  down = a_down ? a : b;
  up = a_down ? b : a;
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
