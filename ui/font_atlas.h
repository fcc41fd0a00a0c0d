#pragma once
// Text for the scenes (messages, countdown): glyphs rasterized once into an alpha atlas by
// Dear ImGui's font builder (stb_truetype), laid out here as textured triangles.
//
// The font is DejaVu Sans from Debian's fonts-dejavu-core (scripts/deps.sh). It is built at
// a few sizes and each text uses the smallest one at least as large as it needs, scaled
// down, so large countdown digits stay sharp.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ui/draw_list.h"
#include "ui/tessellate.h"

struct ImFontAtlas;
struct ImFont;

namespace balance::ui {

inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class FontAtlas {
 public:
  // Throws std::runtime_error naming the file (and the Debian package) if it cannot be read.
  explicit FontAtlas(const std::string& ttf_path = kDefaultFontPath);
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  const unsigned char* alpha() const { return alpha_; }  // width x height, one byte per texel

  // Appends the glyph quads of `t` (anchor = baseline reference point, aligned by t.align).
  void layout(const Text& t, std::vector<Vertex>& out) const;
  // Advance width of `text` at size_px (px).
  double textWidth(std::string_view text, double size_px) const;

 private:
  const ImFont* pick(double size_px) const;

  std::vector<unsigned char> ttf_;
  std::unique_ptr<ImFontAtlas> atlas_;
  std::vector<ImFont*> fonts_;  // ascending sizes
  unsigned char* alpha_ = nullptr;
  int width_ = 0, height_ = 0;
};

}  // namespace balance::ui
