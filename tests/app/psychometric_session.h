#pragma once
// The protocol of the psychometric CLI tests (subject_cli_test.cpp, report_cli_test.cpp): the
// stick (l = 1 m, force) with a practice trial, a constant-stimuli block (visual delay 0.01,
// 0.02, 0.04, 0.06 s, 4 repetitions, shuffled) and a 1-up/1-down staircase on the visual delay
// (steps 0.02 then 0.01 s, 6 reversals or 16 trials); 8 s trials; the model subject (P = 1.2
// N/rad, D = 0.2 N s/rad, own delay 0.08 s: stable below 0.039 s of imposed delay in linear
// theory) with 0.15 N of motor noise, which makes its outcomes near that limit random.

namespace balance::testing {

inline constexpr const char* kPsychometricProtocol = R"(
[study]
name = "psychometric-test"
version = "1"
description = "Stick, constant stimuli and a staircase on the visual delay"

[defaults]
plant = "stick-cart"
actuation = "force"
params = { l = 1.0 }
duration = 8.0
countdown = 0.0
feedback = 0.0
rest = 0.0
initial = { phi = 0.05 }
initial_jitter = { phi = 0.02 }
input = { gain = 1.0, dead_zone = 0.02 }
success.mode = "survive"

[defaults.model]
gains = { P = 1.2, D = 0.2 }
reaction_delay = 0.08
noise = 0.15

[[blocks]]
name = "practice"
practice = true

[[blocks]]
name = "constant"
order = "shuffled"
repetitions = 4
[[blocks.conditions]]
visual_delay = 0.01
[[blocks.conditions]]
visual_delay = 0.02
[[blocks.conditions]]
visual_delay = 0.04
[[blocks.conditions]]
visual_delay = 0.06

[[blocks]]
name = "staircase"
[blocks.staircase]
parameter = "visual_delay"
start = 0.0
steps = [0.02, 0.01]
rule = "1-up/1-down"
harder = "increase"
min = 0.0
max = 0.2
stop_reversals = 6
max_trials = 16
estimate_last = 4
)";

}  // namespace balance::testing
