#pragma once
// The reaction_trials table (schema version 3, data/schema_reaction.sql): one row per
// reaction-time trial (protocols/reaction.h). Declared once as row columns
// (data/row_columns.h): the store's insert, the reader (TrialReader::reactionTrials) and the
// export (reaction_trials.csv / .jsonl, and the HDF5 and MAT tables) use the same list.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "data/row_columns.h"
#include "data/sqlite_db.h"
#include "protocols/trial_sink.h"

namespace balance::data {

struct ReactionTrialRow {
  std::int64_t trial_id = 0;
  std::string task, stimulus;
  bool catch_trial = false;
  double foreperiod = 0.0;
  std::optional<double> onset_t;
  std::optional<std::int64_t> onset_frame;
  std::optional<double> response_t;
  std::string response;
  std::optional<double> rt;
  bool correct = false, anticipation = false, miss = false;
  std::string outcome;
};

// The table's columns in order (trial_id first, exported: it names the trial).
std::span<const RowColumn<ReactionTrialRow>> reactionTrialColumns();

// The row of a trial's ReactionRecord (NaN times and a frame index < 0 become NULL).
ReactionTrialRow reactionTrialRow(std::int64_t trial_id, const protocols::ReactionRecord& r);

// True when the file has the table (a version-1 or -2 file read as it is has not).
bool hasReactionTrials(Db& db);

// Inserts the row. Throws DatabaseError.
void insertReactionTrial(Db& db, const ReactionTrialRow& row);

}  // namespace balance::data
