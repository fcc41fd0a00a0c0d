#include "ui/osmesa_surface.h"

// glcorearb.h first, then osmesa.h (TOOLCHAIN.md).
#include <GL/glcorearb.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace balance::ui {

struct OsMesaSurface::Context {
  OSMesaContext handle = nullptr;
  PFNGLFINISHPROC finish = nullptr;
};

namespace {

GlProc osmesaProc(const char* name) {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

}  // namespace

OsMesaSurface::OsMesaSurface(int width, int height)
    : ctx_(std::make_unique<Context>()), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::runtime_error("off-screen size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is out of range (1..16384)");
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  ctx_->handle = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx_->handle == nullptr)
    throw std::runtime_error("OSMesa could not create a GL 3.3 core context");
  buffer_.resize(std::size_t(width) * height * 4);
  makeCurrent();
  ctx_->finish = reinterpret_cast<PFNGLFINISHPROC>(OSMesaGetProcAddress("glFinish"));
}

OsMesaSurface::~OsMesaSurface() {
  if (ctx_->handle != nullptr) OSMesaDestroyContext(ctx_->handle);
}

GetProcAddressFn OsMesaSurface::procAddress() const {
  return &osmesaProc;
}

void OsMesaSurface::makeCurrent() {
  if (!OSMesaMakeCurrent(ctx_->handle, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

Image OsMesaSurface::capture() const {
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.resize(buffer_.size());
  const std::size_t stride = std::size_t(width_) * 4;
  for (int y = 0; y < height_; ++y) {
    std::copy_n(&buffer_[std::size_t(height_ - 1 - y) * stride], stride, img.pixel(0, y));
  }
  return img;
}

void OsMesaSurface::present() {
  if (ctx_->finish != nullptr) ctx_->finish();
}

}  // namespace balance::ui
