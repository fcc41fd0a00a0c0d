#pragma once
// An adaptive staircase (transformed up-down method; Levitt 1971, J. Acoust. Soc. Am. 49,
// 467-477): a trial parameter moved by the outcomes of the trials run at it, to find the
// subject's limit (the papers' critical delay measured on a person, the shortest stick).
//
// Rule "N-down/M-up": after N successes in a row the parameter moves one step HARDER, after
// M failures in a row one step EASIER ("down" = harder, the psychophysics convention where
// the stimulus goes down as the task gets harder). Which way is harder is declared: for a
// delay it is `increase`, for a stick length `decrease`. The run counters restart after
// every step and whenever the outcome changes. With M = 1 the level converges where the
// probability of success p satisfies p^N = 1/2 (Levitt 1971, table I): 1-down/1-up p = 0.5,
// 2-down/1-up p = 0.707, 3-down/1-up p = 0.794. A deterministic subject (the model subject
// without noise) succeeds below its limit and fails above it, so any rule ends oscillating
// across the limit with the final step size.
//
// Step sizes: steps[k] is used for a step taken after k reversals (the last size once the
// list is exhausted); a reversal is a step whose direction is opposite to the previous
// step's, and the step that makes the reversal already uses the next size. The reversal's
// level is the level of the trial whose outcome caused it. Levels are clamped to
// [min, max]; a clamped step still counts by its intended direction.
//
// Stop: after `stop_reversals` reversals or `max_trials` trials, whichever comes first (0 =
// that rule unused; at least one is set). Estimate: the mean of the last `estimate_last`
// reversal levels (NaN if fewer reversals were reached).

#include <string>
#include <vector>

namespace balance::protocols {

struct StaircaseSpec {
  std::string parameter;      // a numeric trial key (protocols/trial_keys.h): "visual_delay"
  double start = 0.0;         // first level (the parameter's unit)
  std::vector<double> steps;  // > 0, the parameter's unit
  int down = 1;               // successes in a row for a step harder
  int up = 1;                 // failures in a row for a step easier
  bool harder_increases = true;
  double min = 0.0;  // level bounds (inclusive)
  double max = 0.0;
  int stop_reversals = 0;  // 0 = not a stop rule
  int max_trials = 0;      // 0 = not a stop rule
  int estimate_last = 0;   // reversals averaged for the threshold (>= 1)
};

// "2-down/1-up" or "1-up/2-down" (also "1-up/1-down"): fills down and up. False if the text
// is not of that form (counts from 1 to 10).
bool parseStaircaseRule(const std::string& text, int& down, int& up);
std::string staircaseRuleName(const StaircaseSpec& s);

class Staircase {
 public:
  struct Trial {
    double level;
    bool success;
    int step_direction;  // +1 harder, -1 easier, 0 no step after this trial
    bool reversal;       // this trial's step reversed the direction
  };

  // The spec is assumed valid (the parser checked it).
  explicit Staircase(StaircaseSpec spec);

  double level() const { return level_; }
  bool done() const;
  // Records the outcome of a trial run at level(); moves the level by the rule.
  void record(bool success);

  const std::vector<Trial>& history() const { return history_; }
  const std::vector<double>& reversals() const { return reversal_levels_; }
  // Step size the next step will use.
  double currentStep() const;
  // Mean of the last estimate_last reversal levels, NaN if there are fewer.
  double estimate() const;
  const StaircaseSpec& spec() const { return spec_; }

 private:
  StaircaseSpec spec_;
  double level_;
  int successes_ = 0;  // in a row
  int failures_ = 0;   // in a row
  int last_direction_ = 0;
  std::vector<Trial> history_;
  std::vector<double> reversal_levels_;
};

}  // namespace balance::protocols
