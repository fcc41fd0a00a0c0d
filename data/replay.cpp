#include "data/replay.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "data/trial_config_json.h"
#include "sim/enum_names.h"
#include "sim/simulation.h"
#include "sim/trial_runner.h"

namespace balance::data {

namespace {

// |a - b|, infinite when exactly one is NaN; `same` loses its truth unless the bits agree
// (any two NaNs count as the same: SQLite keeps no NaN payload, it stores NULL).
double difference(double logged, double replayed, bool& same) {
  if (std::isnan(logged) && std::isnan(replayed)) return 0.0;
  if (std::bit_cast<std::uint64_t>(logged) != std::bit_cast<std::uint64_t>(replayed)) same = false;
  if (std::isnan(logged) || std::isnan(replayed)) return INFINITY;
  return std::abs(logged - replayed);
}

std::string driveName(ReplayDrive d) {
  static constexpr std::string_view kNames[] = {"auto", "model", "input", "command"};
  return std::string(sim::enumName(d, kNames));
}

sim::Drive simDrive(ReplayDrive d) {
  return d == ReplayDrive::Model   ? sim::Drive::Model
         : d == ReplayDrive::Input ? sim::Drive::Input
                                   : sim::Drive::Command;
}

}  // namespace

ReplayReport replayTrial(TrialReader& reader, std::int64_t trial_id, ReplayDrive drive) {
  const std::optional<TrialRecord> t = reader.trial(trial_id);
  if (!t) throw std::invalid_argument("no trial " + std::to_string(trial_id) + " in the database");
  const sim::TrialConfig c = trialConfigFromJson(t->config_json);
  if (drive == ReplayDrive::Auto) drive = c.model_subject ? ReplayDrive::Model : ReplayDrive::Input;
  if (drive == ReplayDrive::Model && !c.model_subject) {
    throw std::invalid_argument("trial " + std::to_string(trial_id) +
                                " was not played by the model subject: replay its logged input "
                                "(drive input) or commands (drive command)");
  }
  if (drive == ReplayDrive::Input && c.model_subject) {
    // The model's logged input is mv_cmd / gain, which does not map back to mv_cmd exactly.
    throw std::invalid_argument("trial " + std::to_string(trial_id) +
                                " was played by the model subject: replay it with drive model "
                                "or command");
  }
  const sim::ResolvedTrial resolved = sim::resolve(c);
  sim::Simulation s(resolved.plant, resolved.spec);
  // The log, not the trial's duration, says how far to go: every logged step is compared.
  sim::TrialRun run(s, sim::durationSteps(c.duration, c.dt), simDrive(drive));
  const sim::Plant& p = s.plant();
  const int width = p.stateSize();
  std::array<int, sim::kMaxState> column{};
  for (int i = 0; i < width; ++i) {
    for (int k = 0; k < 6; ++k) {
      if (p.stateName(i) == kStateColumns[k]) column[i] = k;
    }
  }

  ReplayReport r;
  r.trial_id = trial_id;
  r.drive = driveName(drive);
  r.outcome_logged = t->outcome;
  r.survival_logged_s = t->survival_s;
  bool stopped = false;
  reader.forEachSample(trial_id, [&](const StoredSample& x) {
    ++r.steps_logged;
    if (stopped) return;
    while (s.stepIndex() < x.step) {
      // A sample lost to a full queue: the model needs no input, the other drives do.
      if (drive != ReplayDrive::Model) {
        stopped = true;
        r.complete = false;
        r.note = "the input of step " + std::to_string(s.stepIndex()) +
                 " was not logged (queue overflow): compared up to the step before";
        return;
      }
      run.stepOnce();
    }
    if (s.stepIndex() > x.step) {
      throw std::invalid_argument("trial " + std::to_string(trial_id) + ": step " +
                                  std::to_string(x.step) + " logged twice or out of order");
    }
    const sim::StepRecord& rec = run.stepOnce({x.input, x.mv_cmd});
    bool same = true;
    for (int i = 0; i < width; ++i) {
      const int col = column[i];
      const double logged = x.has_state[col] ? x.state[col] : std::nan("");
      const double d = difference(logged, rec.state[i], same);
      if (d > r.max_state_diff) {
        r.max_state_diff = d;
        r.worst_state = p.stateName(i);
        r.worst_step = x.step;
      }
      const double shown = x.has_perceived[col] ? x.perceived[col] : std::nan("");
      r.max_perceived_diff =
          std::max(r.max_perceived_diff, difference(shown, rec.displayed[i], same));
    }
    r.max_mv_cmd_diff = std::max(r.max_mv_cmd_diff, difference(x.mv_cmd, rec.mv_cmd, same));
    r.max_mv_diff = std::max(r.max_mv_diff, difference(x.mv, rec.mv, same));
    r.max_input_diff = std::max(r.max_input_diff, difference(x.input, rec.input, same));
    if (!same) r.bit_identical = false;
    ++r.steps_compared;
  });
  if (s.failure() != nullptr) r.fall_replayed_s = s.failureTime();
  return r;
}

}  // namespace balance::data
