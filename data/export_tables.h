#pragma once
// What every export format holds besides the samples, written once for all of them through a
// TableDestination (data/table_sink.h): the trials table (trials.csv), events and frames, and
// for the single-file formats (HDF5, MAT) a sessions table (the CSV export keeps
// sessions.json). A table added to writeTables() lands in the CSV, JSON Lines, HDF5 and MAT
// exports with no code per format.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "data/table_sink.h"
#include "data/trial_reader.h"
#include "data/trial_summary.h"

namespace balance::data {

// What an export holds: the selected trials (session, index order), their sessions, and
// every plant parameter any of them names (the param_<name> columns, sorted).
struct ExportPlan {
  std::vector<TrialRecord> trials;
  std::map<std::int64_t, SessionRecord> sessions;
  std::vector<std::string> params;
  bool whole_sessions = true;        // no trial list: session events (no trial) are exported too
  std::int64_t planned_samples = 0;  // for a progress line: the trials' n_samples (or end_t/dt)
};
ExportPlan planExport(TrialReader& reader, const TrialSelection& selection);

// The identity (study .. condition; with_uuid: the session's uuid after its id) and condition
// (plant .. param_<name>) cells of a trial, as samples.csv and trials.csv begin.
void writeIdentity(TableSink& w, const SessionRecord& s, const TrialRecord& t,
                   bool with_uuid = false);
void writeCondition(TableSink& w, const TrialRecord& t, const std::vector<std::string>& params);

struct TablesWritten {
  std::int64_t events = 0, frames = 0, identifications = 0, reaction_trials = 0;
};
// Writes "trials" (summaries[i] belongs to plan.trials[i]), "events", "frames",
// "identifications", "reaction_trials", and with
// `sessions_table` "sessions", in that order.
TablesWritten writeTables(TrialReader& reader, const ExportPlan& plan,
                          const std::vector<TrialSummary>& summaries, TableDestination& dest,
                          bool sessions_table);

// The "trials" table alone (writeTables' first).
void writeTrialsTable(const ExportPlan& plan, const std::vector<TrialSummary>& summaries,
                      TableDestination& dest);

// The sessions table's columns (every field of sessions.json's sessions but trial_ids, which
// the trials table's session_id gives; display and input flattened).
std::vector<std::string> sessionTableColumns();

}  // namespace balance::data
