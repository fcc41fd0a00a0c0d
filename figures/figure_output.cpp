// Figure files: PNG through the project's one PNG writer (image/png_io.h), SVG and PDF
// through cairo's vector surfaces (1 px of the figure = 1 pt).

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>

#include "figures/figure.h"
#include "figures/page.h"
#include "image/png_io.h"

namespace balance::figures {

namespace {

struct SurfaceFree {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextFree {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceFree>;
using Context = std::unique_ptr<cairo_t, ContextFree>;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void check(cairo_status_t st, const std::string& path) {
  if (st != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(path + ": cannot write the figure (" + cairo_status_to_string(st) +
                             ")");
  }
}

// Cairo's ARGB32 pixels (native-endian words, alpha premultiplied) as straight RGBA bytes.
image::Image toImage(cairo_surface_t* s) {
  cairo_surface_flush(s);
  image::Image img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  img.rgba.resize(static_cast<std::size_t>(img.width) * img.height * 4);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < img.height; ++y) {
    const unsigned char* row = data + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < img.width; ++x) {
      std::uint32_t w;
      std::memcpy(&w, row + 4 * x, 4);
      const unsigned a = w >> 24;
      unsigned c[3] = {(w >> 16) & 0xFF, (w >> 8) & 0xFF, w & 0xFF};
      std::uint8_t* out = img.pixel(x, y);
      for (int k = 0; k < 3; ++k) {
        out[k] = static_cast<std::uint8_t>(a == 0 ? 0 : (c[k] * 255 + a / 2) / a);
      }
      out[3] = static_cast<std::uint8_t>(a);
    }
  }
  return img;
}

}  // namespace

FigureFormat formatOf(const std::string& path) {
  const std::string p = lower(path);
  if (endsWith(p, ".png")) return FigureFormat::Png;
  if (endsWith(p, ".svg")) return FigureFormat::Svg;
  if (endsWith(p, ".pdf")) return FigureFormat::Pdf;
  throw std::invalid_argument("'" + path + "': a figure file ends in .png, .svg or .pdf");
}

namespace {

// A drawing of w x h as pixels, or as the file `path` names (formatOf).
image::Image renderDrawing(int w, int h, const std::function<void(cairo_t*)>& draw) {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  check(cairo_surface_status(s.get()), "figure");
  Context cr(cairo_create(s.get()));
  draw(cr.get());
  check(cairo_status(cr.get()), "figure");
  return toImage(s.get());
}

void saveDrawing(const std::string& path, int w, int h, const std::function<void(cairo_t*)>& draw) {
  const FigureFormat f = formatOf(path);
  if (f == FigureFormat::Png) {
    image::writePng(path, renderDrawing(w, h, draw), image::kCompactPngLevel);
    return;
  }
  Surface s(f == FigureFormat::Svg ? cairo_svg_surface_create(path.c_str(), w, h)
                                   : cairo_pdf_surface_create(path.c_str(), w, h));
  check(cairo_surface_status(s.get()), path);
  {
    Context cr(cairo_create(s.get()));
    draw(cr.get());
    check(cairo_status(cr.get()), path);
  }
  cairo_surface_finish(s.get());
  check(cairo_surface_status(s.get()), path);
}

}  // namespace

Rendered Figure::render() const {
  Rendered r;
  r.image = renderDrawing(width_, height_, [&](cairo_t* cr) { draw(cr, &r.layout); });
  return r;
}

void Figure::save(const std::string& path) const {
  saveDrawing(path, width_, height_, [&](cairo_t* cr) { draw(cr); });
}

void Page::add(Figure f) {
  if (f.width() != width_) {
    throw std::invalid_argument("a figure of width " + std::to_string(f.width()) +
                                " on a page of width " + std::to_string(width_));
  }
  figures_.push_back(std::move(f));
}

int Page::height() const {
  int h = 0;
  for (const Figure& f : figures_) h += f.height();
  return h;
}

void Page::draw(cairo_t* cr, std::vector<Layout>* layouts) const {
  double y = 0;
  for (const Figure& f : figures_) {
    cairo_save(cr);
    cairo_translate(cr, 0, y);
    cairo_rectangle(cr, 0, 0, f.width(), f.height());
    cairo_clip(cr);  // a figure paints its background over its whole surface
    Layout l;
    f.draw(cr, &l);
    cairo_restore(cr);
    if (layouts != nullptr) {
      l.top += y;
      l.bottom += y;
      for (TextBox& t : l.texts) {
        t.y0 += y;
        t.y1 += y;
      }
      layouts->push_back(l);
    }
    y += f.height();
  }
}

image::Image Page::render() const {
  return renderDrawing(width_, std::max(1, height()), [&](cairo_t* cr) { draw(cr); });
}

void Page::save(const std::string& path) const {
  saveDrawing(path, width_, std::max(1, height()), [&](cairo_t* cr) { draw(cr); });
}

}  // namespace balance::figures
