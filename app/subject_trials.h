#pragma once
// A subject's trials as psychometric data (sim/analysis/psychometric.h), read through
// data/trial_reader.h: for every finished, non-practice trial of the subject (optionally of
// one session) the value of one condition parameter and whether the trial succeeded.
//
// Success is the outcome `succeeded` (the subject kept the plant up for the trial's length, or
// met the protocol's success criterion); `fell` and `timed_out` are failures; `aborted`,
// `interrupted` and unfinished trials are left out and counted, as are practice trials. The
// same rule the staircases use (protocols/session.cpp records success = succeeded).
//
// The parameter's value per trial, by name (the protocol's trial keys, protocols/README.md):
// a staircase trial's level (condition_json's "staircase"), else `visual_delay`, `duration`,
// `dt`, `input.gain`, `input.dead_zone`, `actuator.quantum`, `actuator.saturation`,
// `model.reaction_delay`, `model.noise` from the trials table's typed columns, a plant
// parameter (`params.l` or `l`) from trial_params, else any number at that dotted path of the
// trial's config_json.
//
// The staircases' own estimates come from the sessions' `staircase_result` events (the mean
// of the last reversal levels, as the session computed it: protocols/staircase.h); for a
// staircase block the session did not finish, the same mean is computed from the trials'
// `staircase` events and the block's estimate_last in the stored protocol text.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "data/trial_reader.h"
#include "sim/analysis/psychometric.h"

namespace balance::app {

struct SubjectTrial {
  std::int64_t id = 0, session = 0;
  int block = 0;
  std::string block_name;
  bool staircase = false;
  double x = 0.0;
  bool success = false;
  std::string outcome;
};

struct StaircaseEstimate {
  std::int64_t session = 0;
  int block = 0;
  std::string block_name, rule;
  int trials = 0;
  std::vector<double> reversals;
  int estimate_last = 0;
  std::optional<double> estimate;  // none when fewer reversals than estimate_last
  bool from_events = false;        // the block unfinished: computed from its `staircase` events
};

struct SubjectData {
  std::string subject, parameter, unit;
  std::vector<std::int64_t> sessions;
  std::vector<SubjectTrial> trials;  // used, in (session, index) order
  int practice = 0;                  // left out: practice trials
  int unfinished = 0;                // left out: aborted, interrupted, running
  int staircase_trials = 0, constant_trials = 0;
  std::vector<StaircaseEstimate> staircases;  // of this parameter
  std::vector<std::int64_t> all_trial_ids;    // every trial of the subject (identifications)
  data::TrialRecord first;                    // the first used trial (its plant, for tau_crit)
};

// The value of `parameter` in a trial, or none if the trial has no such number.
std::optional<double> trialParameter(const data::TrialRecord& t, const std::string& parameter);

// Throws UsageError (exit 2): no subject of that code, no such session of the subject, a
// subject with no finished trials, a parameter no trial has. data::DatabaseError (exit 3) for
// an unreadable file.
SubjectData loadSubjectData(data::TrialReader& reader, const std::string& db,
                            const std::string& subject, std::optional<std::int64_t> session,
                            const std::string& parameter);

// The used trials as binary trials (x, success).
std::vector<sim::BinaryTrial> binaryTrials(const SubjectData& d);

}  // namespace balance::app
