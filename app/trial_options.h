#pragma once
// Command-line options that describe one trial's physics, shared by `simulate`, `analyze`
// and `replay`: --model or --plant/--actuation, --delay, --kernel, --gains, --param, ...
// Values are kept as text and parsed strictly, so each error names its option.

#include <string>
#include <vector>

#include "sim/trial_config.h"

namespace CLI {
class App;
}

namespace balance::app {

struct TrialOptions {
  std::string model;  // paper 000 code, e.g. 1.4.2
  std::string plant;  // or plant + actuation by name
  std::string actuation;
  std::string delay = "0";  // s, the model subject's feedback delay (paper's tau)
  std::string visual_delay = "0";
  std::string kernel = "discrete";
  std::vector<std::string> gains;
  std::vector<std::string> params;
  std::vector<std::string> init;
  std::vector<std::string> thresholds;
  std::string duration = "20";
  std::string seed = "1";
  std::string dt = "0.001";
  std::string sampling = "0";
  std::string quantum = "0";
  std::string saturation;  // empty = none
  std::string motor_delay = "0";
  std::string noise = "0";
  std::string noise_period = "0.01";
  std::string noise_interpolation = "linear";  // between the draws: linear or hold
  std::string servo = "hand";                  // sim/servo.h: hand or ideal
  std::string servo_wn = "100";                // rad/s, sim::kHandServoWn
};

// Registers every option above on `cmd`.
void addTrialOptions(CLI::App& cmd, TrialOptions& o);
// Only --model, --plant and --actuation (the analysis commands add their own others).
void addPlantOptions(CLI::App& cmd, TrialOptions& o);
// --servo and --servo-wn (sim/servo.h), shared by the trial and the analysis commands.
void addServoOptions(CLI::App& cmd, TrialOptions& o);

// Builds and checks the trial (every name is resolved against the plant). Throws UsageError
// naming the offending option and what it accepts.
sim::TrialConfig buildTrialConfig(const TrialOptions& o);

// Refuses a trial that would cost more than sim/trial_budget.h allows, naming the option
// (--dt, --duration, --delay, --visual-delay, --motor-delay) and the limit. Throws UsageError.
void checkTrialBudget(const sim::TrialConfig& c);

}  // namespace balance::app
