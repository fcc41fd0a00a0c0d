#pragma once
// Replay: re-simulate a logged trial from what the database holds (its TrialConfig as JSON,
// its seed, its logged inputs) and compare every logged sample with the re-simulated one.
// The simulator is deterministic (sim/ has no clock and seeds every generator), so the
// expected difference is exactly 0.
//
// How the simulation is driven:
//   Model   the model subject again (sim::Simulation::stepModel) with the logged seed: checks
//           the whole chain, subject model included
//   Input   the logged normalized input u (Simulation::step): a device or script trial
//   Command the logged commanded mv and input (Simulation::stepCommanded): the plant and the
//           actuator path alone
// Auto picks Model for model-subject trials and Input otherwise.

#include <cstdint>
#include <optional>
#include <string>

#include "data/trial_reader.h"

namespace balance::data {

enum class ReplayDrive { Auto, Model, Input, Command };

struct ReplayReport {
  std::int64_t trial_id = 0;
  std::string drive;                 // model, input, command
  std::int64_t steps_logged = 0;
  std::int64_t steps_compared = 0;
  bool complete = true;              // every logged sample was compared
  std::string note;                  // why not, when not
  bool bit_identical = true;         // every compared value has the same bits
  double max_state_diff = 0;         // max |logged - replayed| over state components (state units)
  std::string worst_state;           // the component and step where it occurred
  std::int64_t worst_step = -1;
  double max_perceived_diff = 0;
  double max_mv_cmd_diff = 0;
  double max_mv_diff = 0;
  double max_input_diff = 0;
  std::optional<std::string> outcome_logged;
  std::optional<double> survival_logged_s;
  std::optional<double> fall_replayed_s;  // when the replayed plant failed, if it did
};

// Throws DatabaseError, std::invalid_argument (no such trial, a drive the trial cannot use).
ReplayReport replayTrial(TrialReader& reader, std::int64_t trial_id,
                         ReplayDrive drive = ReplayDrive::Auto);

}  // namespace balance::data
