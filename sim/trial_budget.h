#pragma once
// What one trial may cost, decided before it starts. A physics step that is legal on its own
// (dt in (0, 0.1] s) can still ask for 2e10 steps or a delay history of gigabytes: a lab PC
// then runs out of memory or computes for hours. Every entry point (protocol checks, run,
// simulate, analyze, replay) asks trialBudgetExcess() first and refuses, in one line naming
// the option and the limit, a trial no lab would run.
//
// The limits are far beyond any experiment (a human trial lasts seconds to minutes at 1 kHz,
// human delays are tenths of a second; papers 000-003 use delays below 1 s): they bound the
// cost, they do not restrict the science. Pure computation, no I/O.

#include <optional>
#include <string>

#include "sim/trial_config.h"

namespace balance::sim {

// Physics steps per trial (duration / dt): 13.9 h at 1 kHz, 500 s at 100 kHz.
inline constexpr double kMaxTrialSteps = 5e7;
// Any one delay (reaction, visual, motor), s: a minute, ~100x the longest human delay.
inline constexpr double kMaxDelaySeconds = 60.0;
// States kept for the delays (delayHistorySteps): 2e6 states of at most 6 doubles = 96 MB.
inline constexpr double kMaxHistorySteps = 2e6;
// History kept beyond the longest delay, so a renderer can read a little further back (s).
inline constexpr double kExtraHistorySeconds = 0.5;

// Steps of history a simulation keeps for delays totalling `delays_s` at step dt: the delay,
// the renderer's extra half second, and 3 steps for the interpolation's neighbours.
double delayHistorySteps(double delays_s, double dt);

// The trial field a limit was exceeded by (each entry point names it its own way: --dt on the
// command line, dt in a protocol).
enum class BudgetField { Dt, Duration, ReactionDelay, VisualDelay, MotorDelay };

struct BudgetExcess {
  BudgetField field;
  // Starts with the field's value, says what it costs and the limit, e.g. "1e-09 s makes
  // 2e+10 physics steps in a 20 s trial; the limit is 5e+07 steps per trial: ...".
  std::string message;
};

// The first limit `c` exceeds, or nothing. Values that are not finite or negative are left
// to the trial's own checks.
std::optional<BudgetExcess> trialBudgetExcess(const TrialConfig& c);

}  // namespace balance::sim
