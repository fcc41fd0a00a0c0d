#pragma once
// A subject's reaction times (protocols/reaction.h) from the stored reaction_trials rows of
// the given sessions: the non-practice trials' counts by outcome and the summary of the valid
// RTs (sim/analysis/ex_gaussian.h). Valid: the `correct` responses (a wrong direction, an
// anticipation, a miss and the catch trials are counted, not summarized). Used by
// `analyze subject` and `report`, once per task (simple and choice RTs differ by design, so they
// are never pooled).

#include <cstdint>
#include <string>
#include <vector>

#include "data/trial_reader.h"
#include "sim/analysis/ex_gaussian.h"

namespace balance::app {

struct SubjectRt {
  int trials = 0;  // non-practice reaction trials
  int valid = 0, wrong = 0, anticipations = 0, misses = 0, false_alarms = 0, correct_rejections = 0,
      practice = 0;
  std::vector<double> rts;  // s, the valid ones, in trial order
  sim::RtSummary summary;
};

// `task`: "simple" or "choice".
SubjectRt loadSubjectRt(data::TrialReader& reader, const std::vector<std::int64_t>& sessions,
                        const std::string& task);

inline constexpr const char* kRtTasks[] = {"simple", "choice"};

}  // namespace balance::app
