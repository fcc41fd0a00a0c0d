#pragma once
// Decides, after every physics step, whether the running trial is over and how: the plant
// failed (fell), the success criterion was met (succeeded), or the duration ran out
// (succeeded under `survive`, timed_out under `hold`). Checked on the plant's true state,
// not on the delayed one the subject sees.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "protocols/trial_machine.h"
#include "protocols/trial_spec.h"
#include "sim/trial_runner.h"

namespace balance::protocols {

struct TrialEnding {
  TrialOutcome outcome = TrialOutcome::None;
  double t = 0.0;      // sim time (s): of the fall, of the success, or the duration
  std::string reason;  // "ball left the beam", "x within bounds for 3 s", "duration reached"
};

class TrialCriteria {
 public:
  // Throws sim::SpecError for a state name the plant lacks (a validated spec has none).
  TrialCriteria(const TrialSpec& spec, const sim::Plant& plant, double dt);

  // Call after each step of the trial's run (its end step: sim::durationSteps of the
  // trial's duration); returns the ending once the trial is over.
  std::optional<TrialEnding> afterStep(const sim::TrialRun& run);

 private:
  SuccessCriterion::Mode mode_;
  std::vector<std::pair<int, double>> bounds_;  // state index, bound
  std::int64_t hold_steps_ = 0;
  std::int64_t inside_ = 0;  // consecutive steps within every bound
  std::string hold_reason_;
};

}  // namespace balance::protocols
