#include "figures/text.h"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace balance::figures {

namespace {

// One cairo face per font file for the process's lifetime (cairo caches glyphs per face).
// Held through pointers that are never freed, so they stay reachable to the end (no leak
// report from LeakSanitizer) and no static destructor runs while another thread draws.
cairo_font_face_t* faceFor(const std::string& file) {
  static std::mutex m;
  static FT_Library library = nullptr;
  static auto* faces = new std::map<std::string, cairo_font_face_t*>;
  std::lock_guard lock(m);
  if (library == nullptr && FT_Init_FreeType(&library) != 0) {
    library = nullptr;
    throw std::runtime_error("figures: FreeType could not start");
  }
  const auto it = faces->find(file);
  if (it != faces->end()) return it->second;
  FT_Face face = nullptr;
  if (FT_New_Face(library, file.c_str(), 0, &face) != 0) {
    throw std::runtime_error(
        file + ": cannot read the font (install fonts-dejavu-core: " + "scripts/deps.sh)");
  }
  cairo_font_face_t* f = cairo_ft_font_face_create_for_ft_face(face, 0);
  if (cairo_font_face_status(f) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(file + ": cairo cannot use the font");
  }
  return (*faces)[file] = f;
}

void select(cairo_t* cr, const TextStyle& s) {
  cairo_set_font_face(cr, faceFor(s.font));
  cairo_set_font_size(cr, s.px);
}

}  // namespace

Ink measureText(cairo_t* cr, const TextStyle& s, const std::string& text) {
  select(cr, s);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return {e.x_bearing, e.y_bearing, e.x_bearing + e.width, e.y_bearing + e.height};
}

TextBox drawText(cairo_t* cr, const TextStyle& s, const std::string& text, double x, double y,
                 double hx, double vy, TextBox::Role role, bool vertical) {
  const Ink ink = measureText(cr, s, text);
  TextBox box{role, text, 0, 0, 0, 0};
  cairo_save(cr);
  cairo_set_source_rgba(cr, s.color.r, s.color.g, s.color.b, s.color.a);
  if (!vertical) {
    const double ox = x - (ink.x0 + hx * ink.width()), oy = y - (ink.y0 + vy * ink.height());
    cairo_move_to(cr, ox, oy);
    cairo_show_text(cr, text.c_str());
    box = {role, text, ox + ink.x0, oy + ink.y0, ox + ink.x1, oy + ink.y1};
  } else {
    // Turned a quarter anticlockwise: the text's x runs up the page, its y (down) runs right.
    // On the page the ink spans x in [ox + y0, ox + y1] and y in [oy - x1, oy - x0].
    const double ox = x - (ink.y0 + hx * ink.height());
    const double oy = y + (ink.x1 - vy * ink.width());
    cairo_translate(cr, ox, oy);
    cairo_rotate(cr, -0.5 * std::numbers::pi);
    cairo_move_to(cr, 0.0, 0.0);
    cairo_show_text(cr, text.c_str());
    box = {role, text, ox + ink.y0, oy - ink.x1, ox + ink.y1, oy - ink.x0};
  }
  cairo_restore(cr);
  return box;
}

}  // namespace balance::figures
