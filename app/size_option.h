#pragma once
// "1280x720" -> width and height in pixels, for --size options.

#include <string_view>

namespace balance::app {

struct PixelSize {
  int width = 0;
  int height = 0;
};

// Throws UsageError naming `arg` unless the text is WxH with 16 <= W, H <= 8192.
PixelSize parsePixelSize(std::string_view text, std::string_view arg);

}  // namespace balance::app
