#pragma once
// sim::TrialConfig <-> JSON, exactly: fromJson(toJson(c)) equals c field by field, doubles
// bit for bit (nlohmann-json prints the shortest text that reads back to the same double),
// seeds as unsigned 64-bit integers, the order of every name = value list kept (overrides
// apply in order). The database stores a trial's physics this way (trials.config_json) and
// replay rebuilds the simulation from it.
//
// Format (one object; every key optional on input, defaults as in sim/trial_config.h):
//   {"plant": "ball-beam", "params": [["m1", 2.5]], "actuation": "torque", "dt": 0.001,
//    "duration": 20, "visual_delay": 0, "visual_interpolation": "linear",
//    "mapping": {"gain": 1, "dead_zone": 0},
//    "actuator": {"saturation": "inf", "quantum": 0, "sampling_period": 0, "motor_delay": 0,
//                 "servo": "hand", "servo_wn": 100},
//    "model_subject": true, "gains": [["Px", -12.18]], "reaction_delay": 0.08,
//    "kernel": "discrete", "thresholds": [], "motor_noise": 0, "noise_period": 0.01,
//    "noise_interpolation": "linear", "noise_tau": 0, "output_lag": 0, "seed": 1, "initial": [["x",
//    0.1]]}
// Non-finite numbers, which JSON lacks, are the strings "inf", "-inf", "nan".
// A record without "actuator.servo" or "noise_interpolation" (written before issue 18) reads as
// "ideal" and "hold", what it ran with, so it replays bit for bit.
// An unknown key is an error (a misspelt key must not silently mean "default").

#include <stdexcept>
#include <string>

#include "sim/trial_config.h"

namespace balance::data {

class ConfigJsonError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

std::string trialConfigToJson(const sim::TrialConfig& c);
// Throws ConfigJsonError naming the offending key.
sim::TrialConfig trialConfigFromJson(const std::string& text);

}  // namespace balance::data
