// The one PNG writer and reader (image/png_io.h): every pixel survives a round trip at each
// zlib level the project uses; the golden images of tests/ui/golden, which the same writer
// made at level 9, re-encode to the very same bytes (so moving the writer here changed no
// file); bad paths and bad files fail naming the file.

#include "image/png_io.h"
#include "tests/temp_files.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace balance::image {
namespace {
namespace BALANCE_UNITY_ID {

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "png_io_test_" + name;
}

Image noise(int w, int h, unsigned seed) {
  Image img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  std::mt19937 rng(seed);
  for (auto& b : img.rgba) b = static_cast<std::uint8_t>(rng() & 0xFF);
  return img;
}

TEST(PngIo, EveryPixelSurvivesARoundTripAtEachLevel) {
  const Image img = noise(37, 23, 7);  // odd sizes: no row padding assumed anywhere
  for (int level : {1, kFastPngLevel, kCompactPngLevel, 9}) {
    const std::string path = temp("round_trip.png");
    writePng(path, img, level);
    const Image back = readPng(path);
    EXPECT_EQ(back.width, img.width);
    EXPECT_EQ(back.height, img.height);
    EXPECT_TRUE(back.rgba == img.rgba) << "level " << level;
    std::remove(path.c_str());
  }
}

TEST(PngIo, GoldenImagesReencodeToTheSameBytes) {
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(BALANCE_GOLDEN_DIR)) {
    if (e.path().extension() != ".png") continue;
    const std::string path = e.path().string(), again = temp("golden_again.png");
    writePng(again, readPng(path), 9);  // the golden test's level
    EXPECT_TRUE(testing::readFile(again) == testing::readFile(path)) << path;
    std::remove(again.c_str());
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(PngIo, AnUnwritablePathFailsNamingTheFile) {
  const std::string path = "/nonexistent-dir/x.png";
  try {
    writePng(path, noise(4, 4, 1));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(PngIo, AnInvalidImageIsRefused) {
  Image bad = noise(4, 4, 1);
  bad.rgba.pop_back();
  EXPECT_THROW(writePng(temp("bad.png"), bad), std::runtime_error);
}

TEST(PngIo, ANonPngFileFailsNamingTheFile) {
  const std::string path = temp("not_a.png");
  std::ofstream(path) << "plain text, not a PNG";
  try {
    readPng(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(readPng(temp("missing.png")), std::runtime_error);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::image
