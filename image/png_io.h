#pragma once
// The project's one PNG writer and reader (libpng): off-screen frames and screenshots (ui/),
// golden images (tests/ui), figures (figures/). Lives below both ui/ and figures/ so neither
// depends on the other for it, and links libpng only (no SDL, GL or cairo).

#include <string>

#include "image/image.h"

namespace balance::image {

// zlib level 1-3 with the SUB filter: ~10x faster than default settings for the scenes'
// flat colours, files ~1.5x larger (TOOLCHAIN.md: ~10 ms per 1280x720 frame).
inline constexpr int kFastPngLevel = 2;
// Figures are written once and kept (docs/, papers): smaller files are worth the time.
inline constexpr int kCompactPngLevel = 6;

// Writes an 8-bit RGBA PNG (SUB filter, the given zlib level 0-9). Throws
// std::runtime_error naming the file on failure.
void writePng(const std::string& path, const Image& img, int zlib_level = kFastPngLevel);
// Reads any 8-bit PNG as RGBA. Throws std::runtime_error naming the file on failure.
Image readPng(const std::string& path);

}  // namespace balance::image
