#pragma once
// What the subject sees in a reaction trial (protocols/reaction.h) in the window: a fixation
// cross at the centre from the countdown to the outcome, and the stimulus once it is due:
// simple task, a filled disc at the centre; choice task, the disc left or right of the
// fixation. Screen-space shapes (px), tagged "reaction_fixation" and "reaction_stimulus" (the
// tests find the stimulus frame by its tag).

#include "ui/draw_list.h"

namespace balance::lab {

// `stimulus`: 0 the centre disc, -1 left, +1 right; drawn only when `shown`.
void addReactionView(double width_px, double height_px, bool shown, int stimulus,
                     ui::DrawList& out);

}  // namespace balance::lab
