#pragma once
// An RGBA8 image with rows top-down (as PNG files and screens have them; glReadPixels
// returns rows bottom-up and is flipped on read). The one pixel buffer that the GL renderer's
// frames, the golden images and the figures' PNG files share.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace balance::image {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
  std::uint8_t* pixel(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

}  // namespace balance::image
