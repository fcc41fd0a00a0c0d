#include "data/reaction_trials.h"

#include <cmath>

#include "data/row_insert.h"

namespace balance::data {

namespace {

using R = ReactionTrialRow;

constexpr RowColumn<R> kColumns[] = {
    {"trial_id", &R::trial_id},
    {"task", &R::task},
    {"stimulus", &R::stimulus},
    {"catch_trial", &R::catch_trial},
    {"foreperiod", &R::foreperiod},
    {"onset_t", &R::onset_t},
    {"onset_frame", &R::onset_frame},
    {"response_t", &R::response_t},
    {"response", &R::response},
    {"rt", &R::rt},
    {"correct", &R::correct},
    {"anticipation", &R::anticipation},
    {"miss", &R::miss},
    {"outcome", &R::outcome},
};

std::optional<double> orNull(double v) {
  return std::isnan(v) ? std::nullopt : std::optional<double>(v);
}

}  // namespace

std::span<const RowColumn<ReactionTrialRow>> reactionTrialColumns() {
  return kColumns;
}

ReactionTrialRow reactionTrialRow(std::int64_t trial_id, const protocols::ReactionRecord& r) {
  ReactionTrialRow row;
  row.trial_id = trial_id;
  row.task = r.task;
  row.stimulus = r.stimulus;
  row.catch_trial = r.catch_trial;
  row.foreperiod = r.foreperiod;
  row.onset_t = orNull(r.onset_t);
  if (r.onset_frame >= 0) row.onset_frame = r.onset_frame;
  row.response_t = orNull(r.response_t);
  row.response = r.response;
  row.rt = orNull(r.rt);
  row.correct = r.correct;
  row.anticipation = r.anticipation;
  row.miss = r.miss;
  row.outcome = r.outcome;
  return row;
}

bool hasReactionTrials(Db& db) {
  return db.hasTable("reaction_trials");
}

void insertReactionTrial(Db& db, const ReactionTrialRow& row) {
  insertRow(db, "reaction_trials", reactionTrialColumns(), row, "storing the reaction trial");
}

}  // namespace balance::data
