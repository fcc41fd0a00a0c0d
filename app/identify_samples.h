#pragma once
// A stored trial as subject identification's input (sim/analysis/identify.h), read through
// data/trial_reader.h: its plant and physics from config_json, the perceived state from the
// displayed columns (perceived_*), and the subject's output: the logged mv_cmd for a model
// subject; for a device or script trial input_gain * u (the logged normalized input u, clamped
// to the device's [-1, 1]), the map u -> mv_cmd inverted without its dead zone. The dead zone
// is on the plant's side of the subject's output (what the hand does is the law; the zone only
// changes what reaches the plant), so it does not bias the law; saturation does: where u sits
// at +-1 the hand's output is clipped, not law + noise. Both are counted, so the command can
// say what they did.

#include <cstdint>
#include <string>

#include "data/trial_reader.h"
#include "sim/analysis/identify.h"

namespace balance::app {

struct StoredTrialSamples {
  sim::TrialSamples samples;
  data::TrialRecord record;
  double dead_zone_fraction = 0.0;  // device trials: samples with |u| <= dead zone (> 0)
  double saturated_fraction = 0.0;  // device trials: samples with |u| >= 1
  std::string note;                 // one line when either is worth a warning, else ""
};

// A stored trial's record and its config, resolved, without its samples. Throws UsageError
// (exit 2) for a trial id that does not exist, data::DatabaseError (exit 3) for a config that
// cannot be read or run.
struct StoredTrialConfig {
  data::TrialRecord record;
  sim::TrialConfig config;
  sim::ResolvedTrial resolved;
};
StoredTrialConfig loadTrialConfig(data::TrialReader& reader, const std::string& db,
                                  std::int64_t trial_id);

// Throws UsageError (exit 2) for a trial id that does not exist, or (when `require_samples`)
// a trial with no samples; data::DatabaseError (exit 3) for a config that cannot be read.
// Without `require_samples` an empty trial comes back empty (identify() calls it too short).
StoredTrialSamples loadTrialSamples(data::TrialReader& reader, const std::string& db,
                                    std::int64_t trial_id, bool require_samples = true);

}  // namespace balance::app
