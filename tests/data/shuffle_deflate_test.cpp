// The sample chunks the HDF5 export compresses itself (data/shuffle_deflate.h): shuffled as
// H5Z_filter_shuffle does (byte j of element i at j * n + i, checked on a hand-made input)
// and a zlib stream that zlib inflates back to the input bit for bit, for each strategy.

#include "data/shuffle_deflate.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

TEST(ShuffleDeflate, ShufflesBytesAsHdf5Does) {
  // Three 4-byte elements 0x03020100, 0x13121110, 0x23222120 (little endian): shuffled, the
  // low bytes of all three come first.
  const std::uint32_t in[3] = {0x03020100u, 0x13121110u, 0x23222120u};
  const std::vector<unsigned char> z = shuffleDeflate(in, 4, 3, {});
  std::vector<unsigned char> shuffled(12);
  uLongf size = 12;
  ASSERT_EQ(uncompress(shuffled.data(), &size, z.data(), static_cast<uLong>(z.size())), Z_OK);
  ASSERT_EQ(size, 12u);
  EXPECT_EQ(shuffled, (std::vector<unsigned char>{0x00, 0x10, 0x20, 0x01, 0x11, 0x21, 0x02, 0x12,
                                                  0x22, 0x03, 0x13, 0x23}));
}

TEST(ShuffleDeflate, InflatesBackBitForBitForEachStrategy) {
  std::vector<double> x(65536);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(1e-3 * static_cast<double>(i));
  x[7] = std::nan("");
  for (const int strategy : {Z_DEFAULT_STRATEGY, Z_RLE, Z_HUFFMAN_ONLY}) {
    const auto z = shuffleDeflate(x.data(), sizeof(double), x.size(), {1, strategy});
    EXPECT_LT(z.size(), x.size() * sizeof(double)) << strategy;
    const auto back = inflateUnshuffle(z, sizeof(double), x.size());
    ASSERT_EQ(back.size(), x.size() * sizeof(double));
    EXPECT_EQ(std::memcmp(back.data(), x.data(), back.size()), 0) << strategy;
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
