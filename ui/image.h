#pragma once
// ui/'s names for the shared image buffer and the one PNG writer (image/png_io.h): frames,
// screenshots and golden images are written by the same libpng code as the figures.

#include "image/image.h"
#include "image/png_io.h"

namespace balance::ui {

using image::Image;
using image::kFastPngLevel;
using image::readPng;
using image::writePng;

}  // namespace balance::ui
