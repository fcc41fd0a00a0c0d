#pragma once
// Text on a cairo context (cairo's text API over a FreeType face read from a font file),
// placed by its measured ink so that labels line up on ticks and nothing is cut at the
// figure's edge.

#include <string>

#include "figures/color.h"
#include "figures/figure.h"

namespace balance::figures {

struct TextStyle {
  std::string font;  // a font file (FigureStyle::font or bold_font)
  double px = 14.0;
  Color color = kBlack;
};

// The ink of a text drawn with its origin (left end of the baseline) at (0, 0), y down.
struct Ink {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

Ink measureText(cairo_t* cr, const TextStyle& s, const std::string& text);

// Draws `text` so that the point (hx, vy) of its ink box lies at (x, y): hx and vy in [0, 1]
// from the ink's left/top (0) to its right/bottom (1). Vertical text reads bottom to top,
// and hx, vy then refer to the turned box as it appears. Returns the ink's box.
TextBox drawText(cairo_t* cr, const TextStyle& s, const std::string& text, double x, double y,
                 double hx, double vy, TextBox::Role role, bool vertical = false);

}  // namespace balance::figures
