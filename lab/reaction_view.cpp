#include "lab/reaction_view.h"

#include <algorithm>

#include "ui/color.h"

namespace balance::lab {

void addReactionView(double width_px, double height_px, bool shown, int stimulus,
                     ui::DrawList& out) {
  const double cx = width_px / 2, cy = height_px / 2;
  const double unit = std::min(width_px, height_px);
  const double arm = 0.03 * unit, thick = std::max(2.0, 0.006 * unit);
  out.add("reaction_fixation", ui::Space::Screen,
          ui::Segment{{cx - arm, cy}, {cx + arm, cy}, thick, ui::palette::kText});
  out.add("reaction_fixation", ui::Space::Screen,
          ui::Segment{{cx, cy - arm}, {cx, cy + arm}, thick, ui::palette::kText});
  if (!shown) return;
  // Choice: a quarter of the window's width from the centre, so the fixation stays visible.
  const double x = cx + stimulus * 0.25 * width_px;
  out.add("reaction_stimulus", ui::Space::Screen,
          ui::Circle{{x, cy}, 0.08 * unit, ui::palette::kFlashOn});
}

}  // namespace balance::lab
