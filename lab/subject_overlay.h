#pragma once
// What the subject reads over the scene, from the session's phase: the block's instructions
// (word-wrapped), "trial 4 of 20 / get ready", the countdown's digits, nothing while the
// trial runs, the outcome's feedback ("well done", "it fell", "time is up"), "rest",
// "break", "paused", the end; and the hold's reason when the loop holds the session.
// Plain text for ui::Scene: no window, no clock (`now` is session time).

#include <optional>
#include <string>

#include "lab/hold.h"
#include "protocols/session.h"
#include "ui/scene.h"

namespace balance::lab {

inline constexpr std::size_t kMessageLineChars = 48;  // instructions are wrapped at this width

// Greedy word wrap (the scene draws one line per '\n').
std::string wrapText(const std::string& text, std::size_t width);

// The scheduled number of trials, or 0 when a staircase block leaves it open.
int scheduledTrials(const protocols::Schedule& s);

// "trial 3 of 20 (practice)", "trial 3" with an open count; empty without a trial.
std::string trialOfN(const protocols::TrialInfo* info, int trials_scheduled);

// The overlay at session time `now`; `target` is the zone drawn under the plant.
ui::SceneOverlay subjectOverlay(const protocols::Session& s, int trials_scheduled, double now,
                                Hold hold, std::optional<ui::TargetZone> target);

}  // namespace balance::lab
