#pragma once
// A chunk of an HDF5 dataset filtered as HDF5's own shuffle + deflate filters would filter
// it, so that the export can compress on the second core while it reads the database (the
// serial HDF5 library runs its filters on the thread that calls H5Dwrite, one chunk after
// another) and hand the result to H5Dwrite_chunk. Every reader decodes it with the filters
// the dataset declares (H5Pset_shuffle, H5Pset_deflate): shuffle puts byte j of element i at
// j * n + i (H5Z_filter_shuffle), and deflate is a zlib-format stream (H5Z_filter_deflate
// inflates with inflateInit, the zlib wrapper).

#include <cstddef>
#include <vector>

namespace balance::data {

struct DeflateSettings {
  int level = 1;  // 1-9
  // zlib's strategy: Z_RLE finds only runs, which is what shuffled doubles have (the sign and
  // exponent bytes of a smooth signal); docs/data.md "Size and speed" has the measurement.
  int strategy = 0;  // Z_DEFAULT_STRATEGY
};

// `n` elements of `element_size` bytes at `data`, shuffled then deflated. Throws
// std::runtime_error only if zlib fails (out of memory).
std::vector<unsigned char> shuffleDeflate(const void* data, std::size_t element_size, std::size_t n,
                                          const DeflateSettings& settings);

// The inverse, for tests: inflate then unshuffle into `n` elements of `element_size` bytes.
std::vector<unsigned char> inflateUnshuffle(const std::vector<unsigned char>& stream,
                                            std::size_t element_size, std::size_t n);

}  // namespace balance::data
