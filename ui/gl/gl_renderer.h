#pragma once
// Stage two of rendering: one OpenGL 3.3 core renderer for a draw list, used unchanged by
// the SDL window and the OSMesa buffer.
//
// Anti-aliasing: geometric, by the tessellation's one-pixel alpha fringe (ui/tessellate.h);
// text is anti-aliased by the font rasterizer. Multisampling can be added on top
// (msaa_samples > 1: drawn into a multisampled framebuffer resolved by glBlitFramebuffer),
// but costs ~20x the render time on llvmpipe, so it is off by default. Blending keeps the
// destination's alpha at 1 over the opaque background (the ImGui OpenGL2 trap of TOOLCHAIN.md does
// not arise).

#include <cstdint>
#include <memory>

#include "ui/draw_list.h"
#include "ui/font_atlas.h"
#include "ui/gl/gl_api.h"
#include "ui/image.h"
#include "ui/tessellate.h"
#include "ui/view.h"

namespace balance::ui {

inline constexpr int kDefaultMsaaSamples = 0;

class GlRenderer {
 public:
  // A GL 3.3 core context must be current. Throws std::runtime_error on a missing function,
  // a shader that does not compile, or an unreadable font.
  explicit GlRenderer(GetProcAddressFn proc, int msaa_samples = kDefaultMsaaSamples);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Draws `list` over the whole of framebuffer 0, whose size is view.width_px x height_px.
  void render(const DrawList& list, const View& view);
  // Framebuffer 0 as a top-down image (waits for the GPU: glFinish is implied).
  Image readPixels(int width, int height) const;
  void finish() const { gl_.Finish(); }

  const GlApi& gl() const { return gl_; }
  const FontAtlas& font() const { return *font_; }
  int samples() const { return samples_; }
  const Mesh& lastMesh() const { return mesh_; }

 private:
  void ensureTarget(int w, int h);
  void drawBatch(const std::vector<Vertex>& v, float sx, float sy, float ox, float oy);

  GlApi gl_;
  std::unique_ptr<FontAtlas> font_;
  int samples_ = 0;
  std::uint32_t program_ = 0, vao_ = 0, vbo_ = 0, font_tex_ = 0;
  std::uint32_t fbo_ = 0, color_rb_ = 0;
  int fbo_w_ = 0, fbo_h_ = 0;
  int loc_scale_ = -1, loc_offset_ = -1, loc_font_ = -1;
  Mesh mesh_;
};

}  // namespace balance::ui
