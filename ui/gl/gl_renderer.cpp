#include "ui/gl/gl_renderer.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace balance::ui {

namespace {

// Positions arrive in metres or pixels and are mapped to clip space by a per-batch affine
// map (scale, offset); u < 0 marks untextured vertices.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_scale;
uniform vec2 u_offset;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(a_pos * u_scale + u_offset, 0.0, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_font;
out vec4 o_color;
void main() {
  float coverage = v_uv.x < 0.0 ? 1.0 : texture(u_font, v_uv).r;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

GLuint compile(const GlApi& gl, GLenum type, const char* src) {
  const GLuint s = gl.CreateShader(type);
  gl.ShaderSource(s, 1, &src, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl.DeleteShader(s);
    throw std::runtime_error(std::string("scene shader does not compile: ") + log);
  }
  return s;
}

}  // namespace

GlRenderer::GlRenderer(GetProcAddressFn proc, int msaa_samples)
    : font_(std::make_unique<FontAtlas>()) {
  gl_.load(proc);
  const GLuint vs = compile(gl_, GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(gl_, GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = gl_.CreateProgram();
  gl_.AttachShader(program_, vs);
  gl_.AttachShader(program_, fs);
  gl_.LinkProgram(program_);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  GLint ok = 0;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("scene shader does not link");
  loc_scale_ = gl_.GetUniformLocation(program_, "u_scale");
  loc_offset_ = gl_.GetUniformLocation(program_, "u_offset");
  loc_font_ = gl_.GetUniformLocation(program_, "u_font");

  gl_.GenVertexArrays(1, &vao_);
  gl_.GenBuffers(1, &vbo_);
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.EnableVertexAttribArray(0);
  gl_.EnableVertexAttribArray(1);
  gl_.EnableVertexAttribArray(2);
  gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, x)));
  gl_.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, u)));
  gl_.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, rgba)));
  gl_.BindVertexArray(0);

  gl_.GenTextures(1, &font_tex_);
  gl_.BindTexture(GL_TEXTURE_2D, font_tex_);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font_->width(), font_->height(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, font_->alpha());
  gl_.BindTexture(GL_TEXTURE_2D, 0);

  GLint max_samples = 0;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(msaa_samples, 0, static_cast<int>(max_samples));
}

GlRenderer::~GlRenderer() {
  if (fbo_ != 0) gl_.DeleteFramebuffers(1, &fbo_);
  if (color_rb_ != 0) gl_.DeleteRenderbuffers(1, &color_rb_);
  if (font_tex_ != 0) gl_.DeleteTextures(1, &font_tex_);
  if (vbo_ != 0) gl_.DeleteBuffers(1, &vbo_);
  if (vao_ != 0) gl_.DeleteVertexArrays(1, &vao_);
  if (program_ != 0) gl_.DeleteProgram(program_);
}

void GlRenderer::ensureTarget(int w, int h) {
  if (samples_ <= 1 || (fbo_ != 0 && w == fbo_w_ && h == fbo_h_)) return;
  if (fbo_ == 0) {
    gl_.GenFramebuffers(1, &fbo_);
    gl_.GenRenderbuffers(1, &color_rb_);
  }
  gl_.BindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, w, h);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("the multisampled framebuffer is incomplete");
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  fbo_w_ = w;
  fbo_h_ = h;
}

void GlRenderer::drawBatch(const std::vector<Vertex>& v, float sx, float sy, float ox, float oy) {
  if (v.empty()) return;
  gl_.Uniform2f(loc_scale_, sx, sy);
  gl_.Uniform2f(loc_offset_, ox, oy);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(),
                 GL_STREAM_DRAW);
  gl_.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
}

void GlRenderer::render(const DrawList& list, const View& view) {
  const int w = view.width_px, h = view.height_px;
  mesh_.clear();
  tessellate(list, view, mesh_,
             [this](const Text& t, std::vector<Vertex>& out) { font_->layout(t, out); });

  ensureTarget(w, h);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? fbo_ : 0);
  gl_.Viewport(0, 0, w, h);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_CULL_FACE);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (samples_ > 1) gl_.Enable(GL_MULTISAMPLE);
  const Color bg = list.background();
  gl_.ClearColor(bg.r, bg.g, bg.b, 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT);

  gl_.UseProgram(program_);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, font_tex_);
  gl_.Uniform1i(loc_font_, 0);
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  // World: ndc = 2 s (p - c) / size; screen: ndc = 2 p / size - 1, y flipped.
  const float s = static_cast<float>(view.px_per_m);
  const float sx = 2.0f * s / w, sy = 2.0f * s / h;
  drawBatch(mesh_.world, sx, sy, static_cast<float>(-sx * view.centre.x),
            static_cast<float>(-sy * view.centre.y));
  drawBatch(mesh_.screen, 2.0f / w, -2.0f / h, -1.0f, 1.0f);
  gl_.BindVertexArray(0);
  gl_.UseProgram(0);
  gl_.Disable(GL_BLEND);

  if (samples_ > 1) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl_.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }
}

Image GlRenderer::readPixels(int width, int height) const {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(std::size_t(width) * height * 4);
  std::vector<std::uint8_t> rows(img.rgba.size());
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // glReadPixels' rows are bottom-up.
  const std::size_t stride = std::size_t(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::copy_n(&rows[std::size_t(height - 1 - y) * stride], stride, img.pixel(0, y));
  }
  return img;
}

}  // namespace balance::ui
