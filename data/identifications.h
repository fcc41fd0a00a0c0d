#pragma once
// The identifications table (schema version 2, data/schema_identifications.sql): one row per
// run of `balancelab analyze identify` on a trial (sim/analysis/identify.h). Declared once as
// row columns (data/row_columns.h): the insert, the reader (TrialReader::identifications) and
// the export (identifications.csv / .jsonl) use the same list.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "data/row_columns.h"
#include "data/sqlite_db.h"

namespace balance::data {

struct IdentificationRow {
  std::int64_t id = 0;
  std::int64_t trial_id = 0;
  std::string method, model, options_json, input_path, quality, reason;
  std::optional<double> tau_s, tau_s_lo, tau_s_hi, tau_profile_lo, tau_profile_hi, tau_total;
  std::optional<double> lag, lag_lo, lag_hi;
  std::string gains_json = "[]";
  std::optional<std::int64_t> noise_order;
  std::optional<double> noise_sd, vaf, vaf_one_step, holdout_vaf, holdout_vaf_one_step;
  std::optional<double> log_likelihood, aic, bic;
  std::optional<std::int64_t> samples_fitted;
  std::int64_t replicates = 0, replicates_failed = 0;
  std::string chart_verdict;
  std::optional<double> rightmost_re, rightmost_im, stable_fraction, tau_crit, delay_ratio;
  std::string margins_json = "[]";
  std::string created_utc;
};

// The table's columns in order (identification_id first, not exported).
std::span<const RowColumn<IdentificationRow>> identificationColumns();

// True when the file has the table (a version-1 file read as it is has not).
bool hasIdentifications(Db& db);

// Inserts the row (its id and, if empty, created_utc are set); returns the new id. Throws
// DatabaseError.
std::int64_t insertIdentification(Db& db, IdentificationRow& row);

}  // namespace balance::data
