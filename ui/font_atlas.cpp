#include "ui/font_atlas.h"

#include <imgui.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace balance::ui {

namespace {

constexpr float kSizes[] = {24.0f, 56.0f, 160.0f};  // px, rasterized sizes

// One code point from UTF-8 (invalid bytes read as '?').
unsigned decode(std::string_view s, std::size_t& i) {
  const auto c = static_cast<unsigned char>(s[i++]);
  if (c < 0x80) return c;
  int extra = (c >= 0xF0) ? 3 : (c >= 0xE0) ? 2 : (c >= 0xC0) ? 1 : -1;
  if (extra < 0) return '?';
  unsigned cp = c & (0x3F >> extra);
  while (extra-- > 0) {
    if (i >= s.size()) return '?';
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return cp;
}

}  // namespace

FontAtlas::FontAtlas(const std::string& ttf_path) : atlas_(std::make_unique<ImFontAtlas>()) {
  std::ifstream f(ttf_path, std::ios::binary);
  ttf_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  if (!f.good() && !f.eof()) ttf_.clear();
  if (ttf_.empty()) {
    throw std::runtime_error("cannot read the font " + ttf_path +
                             " (install Debian's fonts-dejavu-core: scripts/deps.sh)");
  }
  for (float size : kSizes) {
    ImFontConfig cfg;
    cfg.FontDataOwnedByAtlas = false;  // ttf_ keeps the bytes
    cfg.OversampleH = 2;
    cfg.OversampleV = 2;
    ImFont* font = atlas_->AddFontFromMemoryTTF(ttf_.data(), static_cast<int>(ttf_.size()), size,
                                                &cfg, atlas_->GetGlyphRangesDefault());
    if (font == nullptr) throw std::runtime_error("cannot load the font " + ttf_path);
    fonts_.push_back(font);
  }
  int bpp = 0;
  atlas_->GetTexDataAsAlpha8(&alpha_, &width_, &height_, &bpp);
  if (alpha_ == nullptr) throw std::runtime_error("building the font atlas failed");
}

FontAtlas::~FontAtlas() = default;

const ImFont* FontAtlas::pick(double size_px) const {
  for (const ImFont* f : fonts_) {
    if (f->FontSize >= size_px) return f;
  }
  return fonts_.back();
}

double FontAtlas::textWidth(std::string_view text, double size_px) const {
  const ImFont* f = pick(size_px);
  const double s = size_px / f->FontSize;
  double w = 0;
  for (std::size_t i = 0; i < text.size();) {
    const ImFontGlyph* g = f->FindGlyph(static_cast<ImWchar>(decode(text, i)));
    if (g != nullptr) w += g->AdvanceX * s;
  }
  return w;
}

void FontAtlas::layout(const Text& t, std::vector<Vertex>& out) const {
  const ImFont* f = pick(t.size_px);
  const double s = t.size_px / f->FontSize;
  const double w = textWidth(t.text, t.size_px);
  double x = t.anchor.x - (t.align == Align::Centre ? 0.5 * w : t.align == Align::Right ? w : 0.0);
  // Glyph boxes are relative to the line's top; the anchor is on the baseline.
  const double top = t.anchor.y - f->Ascent * s;
  const std::uint32_t col = packColor(t.color);
  const auto v = [&](double px, double py, float u, float tv) {
    out.push_back({static_cast<float>(px), static_cast<float>(py), u, tv, col});
  };
  for (std::size_t i = 0; i < t.text.size();) {
    const ImFontGlyph* g = f->FindGlyph(static_cast<ImWchar>(decode(t.text, i)));
    if (g == nullptr) continue;
    if (g->Visible) {
      const double x0 = x + g->X0 * s, x1 = x + g->X1 * s;
      const double y0 = top + g->Y0 * s, y1 = top + g->Y1 * s;
      v(x0, y0, g->U0, g->V0);
      v(x1, y0, g->U1, g->V0);
      v(x1, y1, g->U1, g->V1);
      v(x0, y0, g->U0, g->V0);
      v(x1, y1, g->U1, g->V1);
      v(x0, y1, g->U0, g->V1);
    }
    x += g->AdvanceX * s;
  }
}

}  // namespace balance::ui
