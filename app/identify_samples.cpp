#include "app/identify_samples.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/cli_util.h"
#include "data/database_error.h"
#include "data/trial_config_json.h"
#include "data/trial_row.h"
#include "sim/analysis/subject_output.h"

namespace balance::app {

namespace {

// More than this fraction of samples at the device's limits is reported as a warning.
constexpr double kSaturationWarning = 0.01;

std::string percent(double f) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * f);
  return b;
}

}  // namespace

StoredTrialConfig loadTrialConfig(data::TrialReader& reader, const std::string& db,
                                  std::int64_t trial_id) {
  StoredTrialConfig out;
  const std::optional<data::TrialRecord> t = reader.trial(trial_id);
  if (!t) {
    throw UsageError("--trial", "no trial " + std::to_string(trial_id) + " in " + db +
                                    " (trials.csv of `balancelab export` lists the trial_id)");
  }
  out.record = *t;
  try {
    out.config = data::trialConfigFromJson(t->config_json);
  } catch (const std::exception& e) {
    throw data::DatabaseError(db + ": trial " + std::to_string(trial_id) +
                              " has an unreadable config (" + e.what() + ")");
  }
  try {
    out.resolved = sim::resolve(out.config);
  } catch (const sim::SpecError& e) {
    throw data::DatabaseError(db + ": trial " + std::to_string(trial_id) +
                              " has a config this balancelab cannot run (" + e.what() + ")");
  }
  return out;
}

StoredTrialSamples loadTrialSamples(data::TrialReader& reader, const std::string& db,
                                    std::int64_t trial_id, bool require_samples) {
  StoredTrialSamples out;
  StoredTrialConfig stored = loadTrialConfig(reader, db, trial_id);
  out.record = std::move(stored.record);
  const data::TrialRecord* t = &out.record;
  const sim::TrialConfig& c = stored.config;
  const sim::ResolvedTrial& resolved = stored.resolved;
  const sim::Plant& p = *resolved.plant;
  const int width = p.stateSize();
  std::vector<int> column(static_cast<std::size_t>(width), -1);
  for (int i = 0; i < width; ++i) {
    for (int k = 0; k < 6; ++k) {
      if (p.stateName(i) == data::kStateColumns[static_cast<std::size_t>(k)]) {
        column[static_cast<std::size_t>(i)] = k;
      }
    }
  }
  std::vector<double> perceived, mv;
  const bool device = !c.model_subject;
  const double dead_zone = c.mapping.dead_zone;
  long dead = 0, saturated = 0;
  std::int64_t expected = 0;
  bool gap = false;
  reader.forEachSample(trial_id, [&](const data::StoredSample& s) {
    if (s.step != expected) gap = true;
    ++expected;
    for (int i = 0; i < width; ++i) {
      const int k = column[static_cast<std::size_t>(i)];
      perceived.push_back(k >= 0 && s.has_perceived[static_cast<std::size_t>(k)]
                              ? s.perceived[static_cast<std::size_t>(k)]
                              : std::nan(""));
    }
    if (device) {
      const double u = std::clamp(s.input, -1.0, 1.0);
      dead += dead_zone > 0.0 && std::abs(u) <= dead_zone;
      saturated += std::abs(u) >= 1.0;
    }
    mv.push_back(sim::subjectOutput(c, s.input, s.mv_cmd));
  });
  if (mv.empty() && require_samples) {
    throw UsageError("--trial", "trial " + std::to_string(trial_id) + " of " + db +
                                    " has no samples: nothing to identify");
  }
  if (gap) {
    throw data::DatabaseError(db + ": trial " + std::to_string(trial_id) +
                              " has missing steps in its samples (dropped samples): its "
                              "perceived history is incomplete, so it cannot be identified");
  }
  const auto n = static_cast<long>(mv.size());
  sim::TrialSamples& ts = out.samples;
  ts.plant = resolved.plant;
  ts.spec = resolved.spec;
  ts.device_input = device;
  ts.perceived.resize(n, width);
  ts.mv_cmd.resize(n);
  for (long k = 0; k < n; ++k) {
    ts.mv_cmd[k] = mv[static_cast<std::size_t>(k)];
    for (int i = 0; i < width; ++i)
      ts.perceived(k, i) = perceived[static_cast<std::size_t>(k * width + i)];
  }
  if (t->outcome && *t->outcome == "fell" && t->survival_s) ts.fall_time = *t->survival_s;
  if (device) {
    out.dead_zone_fraction = static_cast<double>(dead) / static_cast<double>(n);
    out.saturated_fraction = static_cast<double>(saturated) / static_cast<double>(n);
    if (out.saturated_fraction > kSaturationWarning) {
      out.note = percent(out.saturated_fraction) +
                 " of the samples have the input at the device's limit (|u| = 1): there the "
                 "output is clipped, not the law, which biases the gains toward zero";
    }
  }
  return out;
}

}  // namespace balance::app
