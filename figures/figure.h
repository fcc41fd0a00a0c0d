#pragma once
// A figure: one pair of axes with layers (figures/layers.h), tick labels, axis labels, a
// title, a legend and a note, drawn with cairo and written as PNG, SVG or PDF by the file's
// extension. Text is measured before it is placed, so no label is clipped at any size.
//
//   figures::Figure f(900, 700);
//   f.setTitle("stick, tau = 0.05 s");
//   f.setX({"P [N/rad]", 0.75, 1.75});
//   f.setY({"D [N s/rad]", 0.0, 0.2});
//   f.add(figures::LineLayer{points, figures::Color::rgb8(30, 60, 200), 2.0, false, "D-curve"});
//   f.save("chart.pdf");
//
// The layout, in pixels (points in SVG/PDF): title on top, the y label turned a quarter to
// the left of the y tick labels, the x tick labels and x label below the axes, then the
// legend (entries flowing in rows) and the note.

#include <string>
#include <variant>
#include <vector>

#include "figures/layers.h"
#include "image/image.h"

typedef struct _cairo cairo_t;

namespace balance::figures {

struct Axis {
  std::string label;  // with its unit, e.g. "Px [N/m]"
  double lo = 0.0, hi = 1.0;
};

struct FigureStyle {
  double title_px = 17.0;
  double label_px = 15.0;
  double tick_px = 14.0;
  double legend_px = 13.0;
  double note_px = 12.0;
  double region_label_px = 20.0;
  double pad = 10.0;              // px around the figure and between its parts
  double tick_length = 6.0;       // px, outward
  double x_tick_spacing = 110.0;  // about one tick per this many px of axis (the x labels
  double y_tick_spacing = 80.0;   // are wider than they are tall)
  // Font files, read with FreeType (not looked up through fontconfig: the same glyphs on
  // every machine with Debian's fonts-dejavu-core, scripts/deps.sh).
  std::string font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::string bold_font = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

  // The sizes above are for a figure of about 900 x 700 px; this one's text and spacing
  // scaled by sqrt(area / that area), kept within [0.75, 1.5] so text stays readable.
  static FigureStyle forSize(int width, int height);
};

// Where a text went (its ink, in pixels from the top left), for tests and for callers that
// place things beside the figure.
struct TextBox {
  enum class Role { Title, XLabel, YLabel, XTick, YTick, Legend, RegionLabel, Note };
  Role role = Role::Title;
  std::string text;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

struct Layout {
  double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;  // the axes' box, px
  Axis x, y;
  std::vector<TextBox> texts;

  double px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * (right - left); }
  double py(double v) const { return bottom - (v - y.lo) / (y.hi - y.lo) * (bottom - top); }
};

struct Rendered {
  image::Image image;  // opaque RGBA
  Layout layout;
};

class Figure {
 public:
  using Layer = std::variant<RegionLayer, HeatMapLayer, LineLayer, ScatterLayer>;

  Figure(int width, int height);  // FigureStyle::forSize(width, height)
  Figure(int width, int height, FigureStyle style);

  void setTitle(std::string t) { title_ = std::move(t); }
  void setNote(std::string n) { note_ = std::move(n); }
  void setX(Axis a);  // throws std::invalid_argument unless lo < hi, both finite
  void setY(Axis a);
  void add(Layer layer);  // throws std::invalid_argument if a grid's values do not fit it
  // An entry of its own (layers with a legend text add theirs in order).
  void addLegend(LegendEntry e) { extra_legend_.push_back(std::move(e)); }

  int width() const { return width_; }
  int height() const { return height_; }

  // Draws onto any cairo context of width() x height() units; fills `layout` if given.
  void draw(cairo_t* cr, Layout* layout = nullptr) const;
  // Rasterised, as the PNG file would hold it.
  Rendered render() const;
  // .png (through image::writePng), .svg or .pdf, by the extension (any case). Throws
  // std::invalid_argument for another extension, std::runtime_error naming the file if it
  // cannot be written.
  void save(const std::string& path) const;

 private:
  std::vector<LegendEntry> legendEntries() const;

  int width_, height_;
  FigureStyle style_;
  std::string title_, note_;
  Axis x_, y_;
  std::vector<Layer> layers_;
  std::vector<LegendEntry> extra_legend_;
};

enum class FigureFormat { Png, Svg, Pdf };
// The format a path's extension names; throws std::invalid_argument naming the path otherwise.
FigureFormat formatOf(const std::string& path);

}  // namespace balance::figures
