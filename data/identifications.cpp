#include "data/identifications.h"

#include "data/database.h"
#include "data/row_insert.h"

namespace balance::data {

namespace {

using R = IdentificationRow;

constexpr RowColumn<R> kColumns[] = {
    {"identification_id", &R::id, false},
    {"trial_id", &R::trial_id},
    {"method", &R::method},
    {"model", &R::model},
    {"options_json", &R::options_json},
    {"input_path", &R::input_path},
    {"quality", &R::quality},
    {"reason", &R::reason},
    {"tau_s", &R::tau_s},
    {"tau_s_lo", &R::tau_s_lo},
    {"tau_s_hi", &R::tau_s_hi},
    {"tau_profile_lo", &R::tau_profile_lo},
    {"tau_profile_hi", &R::tau_profile_hi},
    {"tau_total", &R::tau_total},
    {"lag", &R::lag},
    {"lag_lo", &R::lag_lo},
    {"lag_hi", &R::lag_hi},
    {"gains_json", &R::gains_json},
    {"noise_order", &R::noise_order},
    {"noise_sd", &R::noise_sd},
    {"vaf", &R::vaf},
    {"vaf_one_step", &R::vaf_one_step},
    {"holdout_vaf", &R::holdout_vaf},
    {"holdout_vaf_one_step", &R::holdout_vaf_one_step},
    {"log_likelihood", &R::log_likelihood},
    {"aic", &R::aic},
    {"bic", &R::bic},
    {"samples_fitted", &R::samples_fitted},
    {"replicates", &R::replicates},
    {"replicates_failed", &R::replicates_failed},
    {"chart_verdict", &R::chart_verdict},
    {"rightmost_re", &R::rightmost_re},
    {"rightmost_im", &R::rightmost_im},
    {"stable_fraction", &R::stable_fraction},
    {"tau_crit", &R::tau_crit},
    {"delay_ratio", &R::delay_ratio},
    {"margins_json", &R::margins_json},
    {"created_utc", &R::created_utc},
};

constexpr const char* kInserting = "storing the identification";

}  // namespace

std::span<const RowColumn<IdentificationRow>> identificationColumns() {
  return kColumns;
}

bool hasIdentifications(Db& db) {
  return db.hasTable("identifications");
}

std::int64_t insertIdentification(Db& db, IdentificationRow& row) {
  if (row.created_utc.empty()) row.created_utc = utcNow();
  row.id = insertRow(db, "identifications", identificationColumns(), row, kInserting);
  return row.id;
}

}  // namespace balance::data
