#pragma once
// An RGBA8 image with rows top-down (as PNG files and screens have them; glReadPixels
// returns rows bottom-up and is flipped on read).

#include <cstdint>
#include <string>
#include <vector>

namespace balance::ui {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
  std::uint8_t* pixel(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

// zlib level 1-3 with the SUB filter: ~10x faster than default settings for the scenes'
// flat colours, files ~1.5x larger (TOOLCHAIN.md: ~10 ms per 1280x720 frame).
inline constexpr int kFastPngLevel = 2;

// Writes an 8-bit RGBA PNG. Throws std::runtime_error naming the file on failure.
void writePng(const std::string& path, const Image& img, int zlib_level = kFastPngLevel);
// Reads any 8-bit PNG as RGBA. Throws std::runtime_error naming the file on failure.
Image readPng(const std::string& path);

}  // namespace balance::ui
