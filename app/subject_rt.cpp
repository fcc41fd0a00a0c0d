#include "app/subject_rt.h"

namespace balance::app {

SubjectRt loadSubjectRt(data::TrialReader& reader, const std::vector<std::int64_t>& sessions,
                        const std::string& task) {
  SubjectRt r;
  std::vector<std::int64_t> ids;
  std::vector<bool> practice;
  for (const std::int64_t sid : sessions) {
    data::TrialSelection sel;
    sel.session = sid;
    for (const data::TrialRecord& t : reader.trials(sel)) {
      ids.push_back(t.id);
      practice.push_back(t.practice);
    }
  }
  const std::vector<data::ReactionTrialRow> rows = reader.reactionTrials(ids);
  std::size_t k = 0;
  for (const data::ReactionTrialRow& row : rows) {
    if (row.task != task) continue;
    while (k < ids.size() && ids[k] != row.trial_id) ++k;  // rows come in the order of ids
    if (k < ids.size() && practice[k]) {
      ++r.practice;
      continue;
    }
    ++r.trials;
    const std::string& o = row.outcome;
    if (o == "correct" && row.rt) {
      ++r.valid;
      r.rts.push_back(*row.rt);
    }
    r.wrong += o == "wrong";
    r.anticipations += o == "anticipation";
    r.misses += o == "miss";
    r.false_alarms += o == "false_alarm";
    r.correct_rejections += o == "correct_rejection";
  }
  r.summary = sim::summarizeRt(r.rts);
  return r;
}

}  // namespace balance::app
