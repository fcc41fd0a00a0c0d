// Figure files: PNG through the project's one PNG writer (image/png_io.h), SVG and PDF
// through cairo's vector surfaces (1 px of the figure = 1 pt).

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "figures/figure.h"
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

Rendered Figure::render() const {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_));
  check(cairo_surface_status(s.get()), "figure");
  Context cr(cairo_create(s.get()));
  Rendered r;
  draw(cr.get(), &r.layout);
  check(cairo_status(cr.get()), "figure");
  r.image = toImage(s.get());
  return r;
}

void Figure::save(const std::string& path) const {
  const FigureFormat f = formatOf(path);
  if (f == FigureFormat::Png) {
    image::writePng(path, render().image, image::kCompactPngLevel);
    return;
  }
  Surface s(f == FigureFormat::Svg ? cairo_svg_surface_create(path.c_str(), width_, height_)
                                   : cairo_pdf_surface_create(path.c_str(), width_, height_));
  check(cairo_surface_status(s.get()), path);
  {
    Context cr(cairo_create(s.get()));
    draw(cr.get());
    check(cairo_status(cr.get()), path);
  }
  cairo_surface_finish(s.get());
  check(cairo_surface_status(s.get()), path);
}

}  // namespace balance::figures
