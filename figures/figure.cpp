#include "figures/figure.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>

#include "figures/grid_regions.h"
#include "figures/text.h"
#include "figures/ticks.h"

namespace balance::figures {

namespace {

// Legend marks: a swatch or a short line this wide, then the text.
constexpr double kMarkWidth = 22.0, kGradientWidth = 44.0, kMarkGap = 6.0, kEntryGap = 18.0;
// Regions smaller than this share of the grid get no label (it would cover them).
constexpr double kLabelledRegionShare = 1.0 / 150.0;

void checkAxis(const Axis& a, const char* which) {
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || !(a.lo < a.hi)) {
    throw std::invalid_argument(std::string("figure: the ") + which + " axis needs finite lo < hi");
  }
}

void checkGrid(const Grid& g, std::size_t values) {
  if (g.nx < 1 || g.ny < 1 || !(g.x_lo < g.x_hi) || !(g.y_lo < g.y_hi)) {
    throw std::invalid_argument("figure: a grid needs nx, ny >= 1 and lo < hi on both axes");
  }
  if (values != g.cells()) {
    throw std::invalid_argument("figure: a grid of " + std::to_string(g.cells()) +
                                " cells was given " + std::to_string(values) + " values");
  }
}

void setColor(cairo_t* cr, const Color& c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

bool isRaster(cairo_t* cr) {
  return cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_IMAGE;
}

// A cell's box in device coordinates (edges shared exactly with its neighbours).
void cellPath(cairo_t* cr, const Layout& l, const Grid& g, int i0, int i1, int j) {
  const double x0 = l.px(g.x_lo + i0 * g.dx()), x1 = l.px(g.x_lo + i1 * g.dx());
  const double y0 = l.py(g.y_lo + (j + 1) * g.dy()), y1 = l.py(g.y_lo + j * g.dy());
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
}

// Cells filled without antialiasing on raster surfaces: neighbouring cells then share their
// edge pixels exactly instead of both blending half of them with the background.
void drawRegions(cairo_t* cr, const Layout& l, const RegionLayer& r) {
  const Grid& g = r.grid;
  std::map<int, bool> classes;
  for (int v : r.values) classes[v] = true;
  // One path per class, made of runs of equal cells along each row: the union fills as one
  // (no seams inside a region in SVG/PDF viewers) and the file stays small.
  for (const auto& [value, unused] : classes) {
    cairo_new_path(cr);
    for (int j = 0; j < g.ny; ++j) {
      const int* row = &r.values[static_cast<std::size_t>(j) * g.nx];
      for (int i = 0; i < g.nx;) {
        if (row[i] != value) {
          ++i;
          continue;
        }
        int e = i;
        while (e < g.nx && row[e] == value) ++e;
        cellPath(cr, l, g, i, e, j);
        i = e;
      }
    }
    setColor(cr, r.color(value));
    cairo_fill(cr);
  }
}

void drawHeatMap(cairo_t* cr, const Layout& l, const HeatMapLayer& h) {
  const Grid& g = h.grid;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double v = h.values[static_cast<std::size_t>(j) * g.nx + i];
      if (std::isnan(v)) continue;
      cellPath(cr, l, g, i, i + 1, j);
      setColor(cr, h.scale.at((v - h.lo) / (h.hi - h.lo)));
      cairo_fill(cr);
    }
  }
}

void drawLine(cairo_t* cr, const Layout& l, const LineLayer& line) {
  cairo_new_path(cr);
  bool open = false;
  for (const Point& p : line.points) {
    if (std::isnan(p.x) || std::isnan(p.y)) {
      open = false;
      continue;
    }
    if (open) {
      cairo_line_to(cr, l.px(p.x), l.py(p.y));
    } else {
      cairo_move_to(cr, l.px(p.x), l.py(p.y));
      open = true;
    }
  }
  cairo_save(cr);
  setColor(cr, line.color);
  cairo_set_line_width(cr, line.width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  if (line.dashed) {
    const double dash[] = {3.0 * line.width, 2.0 * line.width};
    cairo_set_dash(cr, dash, 2, 0.0);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void drawScatter(cairo_t* cr, const Layout& l, const ScatterLayer& s) {
  setColor(cr, s.color);
  for (const Point& p : s.points) {
    if (std::isnan(p.x) || std::isnan(p.y)) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, l.px(p.x), l.py(p.y), s.radius, 0.0, 2.0 * std::numbers::pi);
  }
  cairo_fill(cr);
}

// Labels each large region at its spot, moved inside the axes if it would stick out.
void labelRegions(cairo_t* cr, Layout& l, const RegionLayer& r, const TextStyle& style) {
  const std::size_t min_cells = std::max<std::size_t>(
      static_cast<std::size_t>(std::max(r.label_min_cells, 1)),
      static_cast<std::size_t>(static_cast<double>(r.grid.cells()) * kLabelledRegionShare));
  TextStyle s = style;
  s.color = r.label_color;
  for (const RegionSpot& spot : regionSpots(r.grid, r.values, min_cells)) {
    const std::string text = r.label(spot.value);
    if (text.empty()) continue;
    const Ink ink = measureText(cr, s, text);
    const double cx = l.px(r.grid.x_lo + (spot.i + 0.5) * r.grid.dx());
    const double cy = l.py(r.grid.y_lo + (spot.j + 0.5) * r.grid.dy());
    const double hw = 0.5 * ink.width() + 2.0, hh = 0.5 * ink.height() + 2.0;
    const double x = std::clamp(cx, l.left + hw, std::max(l.left + hw, l.right - hw));
    const double y = std::clamp(cy, l.top + hh, std::max(l.top + hh, l.bottom - hh));
    l.texts.push_back(drawText(cr, s, text, x, y, 0.5, 0.5, TextBox::Role::RegionLabel));
  }
}

// The style with its size reduced until `text` fits in `width` px (titles and labels of
// small figures), but not below kMinTextPx.
TextStyle fitted(cairo_t* cr, TextStyle s, const std::string& text, double width) {
  constexpr double kMinTextPx = 6.0;
  const double w = measureText(cr, s, text).width();
  if (w > width && w > 0.0) s.px = std::max(kMinTextPx, s.px * width / w);
  return s;
}

// The centre that keeps a text of width w inside [lo, hi], nearest to `centre`.
double centredWithin(double centre, double w, double lo, double hi) {
  return std::clamp(centre, lo + 0.5 * w, std::max(lo + 0.5 * w, hi - 0.5 * w));
}

double markWidth(const LegendEntry& e) {
  return e.mark == LegendEntry::Mark::Gradient ? kGradientWidth : kMarkWidth;
}

void drawMark(cairo_t* cr, const LegendEntry& e, double x, double ymid, double h) {
  cairo_save(cr);
  switch (e.mark) {
    case LegendEntry::Mark::Swatch:
      cairo_rectangle(cr, x, ymid - 0.5 * h, kMarkWidth, h);
      setColor(cr, e.color);
      cairo_fill_preserve(cr);
      setColor(cr, kGrey);
      cairo_set_line_width(cr, 0.8);
      cairo_stroke(cr);
      break;
    case LegendEntry::Mark::Line:
      cairo_move_to(cr, x, ymid);
      cairo_line_to(cr, x + kMarkWidth, ymid);
      setColor(cr, e.color);
      cairo_set_line_width(cr, 2.5);
      cairo_stroke(cr);
      break;
    case LegendEntry::Mark::Marker:
      cairo_arc(cr, x + 0.5 * kMarkWidth, ymid, 4.0, 0.0, 2.0 * std::numbers::pi);
      setColor(cr, e.color);
      cairo_fill(cr);
      break;
    case LegendEntry::Mark::Gradient: {
      cairo_pattern_t* p = cairo_pattern_create_linear(x, 0.0, x + kGradientWidth, 0.0);
      const ColorScale scale = e.scale.value_or(ColorScale::viridis());
      constexpr int kStops = 16;
      for (int k = 0; k <= kStops; ++k) {
        const Color c = scale.at(k / double(kStops));
        cairo_pattern_add_color_stop_rgba(p, k / double(kStops), c.r, c.g, c.b, c.a);
      }
      cairo_rectangle(cr, x, ymid - 0.5 * h, kGradientWidth, h);
      cairo_set_source(cr, p);
      cairo_fill(cr);
      cairo_pattern_destroy(p);
      break;
    }
  }
  cairo_restore(cr);
}

struct LegendPlacement {
  std::vector<int> row;  // row of each entry
  std::vector<double> x;
  std::vector<TextStyle> style;  // shrunk where an entry alone is wider than a row
  int rows = 0;
};

LegendPlacement placeLegend(cairo_t* cr, const std::vector<LegendEntry>& entries,
                            const TextStyle& s, double x0, double x1) {
  LegendPlacement p;
  double x = x0;
  for (const auto& e : entries) {
    const double room = x1 - x0 - markWidth(e) - kMarkGap;
    p.style.push_back(fitted(cr, s, e.text, room));
    const double w = markWidth(e) + kMarkGap + measureText(cr, p.style.back(), e.text).x1;
    if (p.rows == 0 || (x + w > x1 && x > x0)) {
      ++p.rows;
      x = x0;
    }
    p.row.push_back(p.rows - 1);
    p.x.push_back(x);
    x += w + kEntryGap;
  }
  return p;
}

// A heat map's range in its legend: six significant digits, as given.
std::string shortNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// About one tick per `spacing` px, and at least two ticks (a step as wide as the axis can
// leave a single tick: then the next smaller step).
std::vector<Tick> axisTicks(const Axis& a, double length_px, double spacing) {
  int target = std::max(2, static_cast<int>(std::floor(length_px / spacing)));
  std::vector<Tick> t = niceTicks(a.lo, a.hi, target);
  while (t.size() < 2 && target < 64) t = niceTicks(a.lo, a.hi, ++target);
  return t;
}

}  // namespace

FigureStyle FigureStyle::forSize(int width, int height) {
  constexpr double kReferenceArea = 900.0 * 700.0;
  const double k = std::clamp(std::sqrt(double(width) * height / kReferenceArea), 0.75, 1.5);
  FigureStyle s;
  for (double* v :
       {&s.title_px, &s.label_px, &s.tick_px, &s.legend_px, &s.note_px, &s.region_label_px, &s.pad,
        &s.tick_length, &s.x_tick_spacing, &s.y_tick_spacing}) {
    *v *= k;
  }
  return s;
}

Figure::Figure(int width, int height)
    : Figure(width, height, FigureStyle::forSize(width, height)) {}

Figure::Figure(int width, int height, FigureStyle style)
    : width_(width), height_(height), style_(std::move(style)) {
  if (width < 16 || height < 16 || width > 20000 || height > 20000) {
    throw std::invalid_argument("figure: size " + std::to_string(width) + " x " +
                                std::to_string(height) + " px is outside 16..20000");
  }
}

void Figure::setX(Axis a) {
  checkAxis(a, "x");
  x_ = std::move(a);
}

void Figure::setY(Axis a) {
  checkAxis(a, "y");
  y_ = std::move(a);
}

void Figure::add(Layer layer) {
  if (const auto* r = std::get_if<RegionLayer>(&layer)) {
    checkGrid(r->grid, r->values.size());
    if (!r->color) throw std::invalid_argument("figure: a region layer needs a colour per class");
  } else if (const auto* h = std::get_if<HeatMapLayer>(&layer)) {
    checkGrid(h->grid, h->values.size());
    if (!(h->lo < h->hi)) throw std::invalid_argument("figure: a heat map needs lo < hi");
  }
  layers_.push_back(std::move(layer));
}

std::vector<LegendEntry> Figure::legendEntries() const {
  std::vector<LegendEntry> out;
  auto push = [&](LegendEntry e) {
    for (const auto& o : out) {
      if (o.mark == e.mark && o.color == e.color && o.text == e.text) return;
    }
    out.push_back(std::move(e));
  };
  for (const auto& layer : layers_) {
    if (const auto* r = std::get_if<RegionLayer>(&layer)) {
      for (const auto& e : r->legend) push(e);
    } else if (const auto* h = std::get_if<HeatMapLayer>(&layer)) {
      if (h->legend.empty()) continue;
      push({LegendEntry::Mark::Gradient, Color{},
            h->legend + " " + shortNumber(h->lo) + " to " + shortNumber(h->hi), h->scale});
    } else if (const auto* l = std::get_if<LineLayer>(&layer)) {
      if (!l->legend.empty()) push({LegendEntry::Mark::Line, l->color, l->legend, std::nullopt});
    } else if (const auto* s = std::get_if<ScatterLayer>(&layer)) {
      if (!s->legend.empty()) push({LegendEntry::Mark::Marker, s->color, s->legend, std::nullopt});
    }
  }
  for (const auto& e : extra_legend_) push(e);
  return out;
}

void Figure::draw(cairo_t* cr, Layout* out) const {
  const FigureStyle& st = style_;
  const double p = st.pad, W = width_, H = height_;
  const TextStyle title{st.bold_font, st.title_px, kBlack}, label{st.font, st.label_px, kBlack};
  const TextStyle tick{st.font, st.tick_px, kBlack}, legend{st.font, st.legend_px, kBlack};
  const TextStyle note{st.font, st.note_px, kGrey};
  const TextStyle region{st.bold_font, st.region_label_px, kBlack};
  Layout l;
  l.x = x_;
  l.y = y_;

  // Heights first: they fix the axes' top and bottom, which fix the y ticks.
  const double digit_h = measureText(cr, tick, "0123456789").height();
  const double title_h = title_.empty() ? 0.0 : measureText(cr, title, title_).height() + p;
  const double xlabel_h = x_.label.empty() ? 0.0 : measureText(cr, label, "Ag[y").height() + p;
  const double ylabel_w = y_.label.empty() ? 0.0 : measureText(cr, label, "Ag[y").height() + p;
  const std::vector<LegendEntry> entries = legendEntries();
  const LegendPlacement legend_at = placeLegend(cr, entries, legend, p, W - p);
  const double legend_row =
      std::max(measureText(cr, legend, "Ag[y").height(), st.legend_px) + 0.4 * st.legend_px;
  const double legend_h = legend_at.rows * legend_row;
  const double note_h = note_.empty() ? 0.0 : measureText(cr, note, note_).height() + p;
  l.top = p + title_h + 0.5 * digit_h;
  l.bottom = H - (p + note_h + (legend_h > 0 ? legend_h + 0.5 * p : 0.0) + xlabel_h + digit_h +
                  st.tick_length + 4.0);
  const std::vector<Tick> yt = axisTicks(y_, l.bottom - l.top, st.y_tick_spacing);
  double ytick_w = 0.0;
  for (const auto& t : yt) ytick_w = std::max(ytick_w, measureText(cr, tick, t.label).x1);
  l.left = p + ylabel_w + ytick_w + 4.0 + st.tick_length;
  const std::vector<Tick> xt = axisTicks(x_, W - p - l.left, st.x_tick_spacing);
  // Room on the right for half the last label, centred on its tick.
  const double last_w = xt.empty() ? 0.0 : measureText(cr, tick, xt.back().label).width();
  l.right = W - std::max(p, 0.5 * last_w + 2.0);
  if (l.right - l.left < 8.0 || l.bottom - l.top < 8.0) {
    throw std::invalid_argument("figure: " + std::to_string(width_) + " x " +
                                std::to_string(height_) + " px leaves no room for the axes");
  }

  setColor(cr, kWhite);
  cairo_paint(cr);

  // The layers, clipped to the axes.
  cairo_save(cr);
  cairo_rectangle(cr, l.left, l.top, l.right - l.left, l.bottom - l.top);
  cairo_clip(cr);
  for (const auto& layer : layers_) {
    cairo_save(cr);
    if (std::holds_alternative<RegionLayer>(layer) || std::holds_alternative<HeatMapLayer>(layer)) {
      if (isRaster(cr)) cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    }
    if (const auto* r = std::get_if<RegionLayer>(&layer)) drawRegions(cr, l, *r);
    if (const auto* h = std::get_if<HeatMapLayer>(&layer)) drawHeatMap(cr, l, *h);
    if (const auto* ln = std::get_if<LineLayer>(&layer)) drawLine(cr, l, *ln);
    if (const auto* s = std::get_if<ScatterLayer>(&layer)) drawScatter(cr, l, *s);
    cairo_restore(cr);
  }
  cairo_restore(cr);
  for (const auto& layer : layers_) {
    const auto* r = std::get_if<RegionLayer>(&layer);
    if (r != nullptr && r->label) labelRegions(cr, l, *r, region);
  }

  // Frame and ticks.
  setColor(cr, kBlack);
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, l.left, l.top, l.right - l.left, l.bottom - l.top);
  cairo_stroke(cr);
  cairo_set_line_width(cr, 1.2);
  for (const auto& t : xt) {
    const double x = l.px(t.value);
    cairo_move_to(cr, x, l.bottom);
    cairo_line_to(cr, x, l.bottom + st.tick_length);
    cairo_stroke(cr);
    l.texts.push_back(drawText(cr, tick, t.label, x, l.bottom + st.tick_length + 4.0, 0.5, 0.0,
                               TextBox::Role::XTick));
  }
  for (const auto& t : yt) {
    const double y = l.py(t.value);
    cairo_move_to(cr, l.left - st.tick_length, y);
    cairo_line_to(cr, l.left, y);
    cairo_stroke(cr);
    l.texts.push_back(drawText(cr, tick, t.label, l.left - st.tick_length - 4.0, y, 1.0, 0.5,
                               TextBox::Role::YTick));
  }
  const double mid_x = 0.5 * (l.left + l.right), mid_y = 0.5 * (l.top + l.bottom);
  double y = l.bottom + st.tick_length + 4.0 + digit_h;
  if (!x_.label.empty()) {
    const TextStyle s = fitted(cr, label, x_.label, W - 2.0 * p);
    const double w = measureText(cr, s, x_.label).width();
    l.texts.push_back(drawText(cr, s, x_.label, centredWithin(mid_x, w, p, W - p), y + 0.6 * p, 0.5,
                               0.0, TextBox::Role::XLabel));
    y += xlabel_h;
  }
  if (!y_.label.empty()) {
    const TextStyle s = fitted(cr, label, y_.label, H - 2.0 * p);
    const double w = measureText(cr, s, y_.label).width();
    l.texts.push_back(drawText(cr, s, y_.label, p, centredWithin(mid_y, w, p, H - p), 0.0, 0.5,
                               TextBox::Role::YLabel, true));
  }
  if (!title_.empty()) {
    l.texts.push_back(drawText(cr, fitted(cr, title, title_, W - 2.0 * p), title_, 0.5 * W, p, 0.5,
                               0.0, TextBox::Role::Title));
  }

  // Legend rows, then the note.
  if (legend_h > 0.0) y += 0.5 * p;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double ymid = y + (legend_at.row[k] + 0.5) * legend_row;
    const double x = legend_at.x[k];
    drawMark(cr, entries[k], x, ymid, 0.55 * legend_row);
    l.texts.push_back(drawText(cr, legend_at.style[k], entries[k].text,
                               x + markWidth(entries[k]) + kMarkGap, ymid, 0.0, 0.5,
                               TextBox::Role::Legend));
  }
  y += legend_h;
  if (!note_.empty()) {
    l.texts.push_back(drawText(cr, fitted(cr, note, note_, W - 2.0 * p), note_, p, y + 0.5 * p, 0.0,
                               0.0, TextBox::Role::Note));
  }
  if (out != nullptr) *out = std::move(l);
}

}  // namespace balance::figures
