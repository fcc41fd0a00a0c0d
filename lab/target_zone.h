#pragma once
// The target zone drawn under the plant: a protocol's hold criterion on the plant's first
// coordinate (x along the beam or track; phi for the reaction wheel) is the zone the subject
// aims for ("ball within 5 cm of centre for 3 s" draws |x| <= 0.05 m). The window, the
// headless frames (run --frames) and `render --db` all draw it from here, so a logged trial's
// pictures show what its subject saw.

#include <cstdint>
#include <optional>
#include <string>

#include "protocols/protocol.h"
#include "protocols/trial_spec.h"
#include "sim/plant.h"
#include "ui/scene.h"

namespace balance::lab {

// The zone of a hold criterion bounding the plant's first coordinate, else none.
std::optional<ui::TargetZone> targetZoneOf(const protocols::TrialSpec& spec,
                                           const sim::Plant& plant);

// A logged trial's spec, found again in its session's stored protocol: block `block`
// (1-based, as the trials table stores it), the condition named `condition`. Null when the
// protocol has no such block or condition.
const protocols::TrialSpec* loggedTrialSpec(const protocols::Protocol& protocol, int block,
                                            const std::string& condition);

}  // namespace balance::lab
