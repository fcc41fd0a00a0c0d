#include "data/shuffle_deflate.h"

#include <zlib.h>

#include <cstring>
#include <stdexcept>

namespace balance::data {

std::vector<unsigned char> shuffleDeflate(const void* data, std::size_t element_size, std::size_t n,
                                          const DeflateSettings& settings) {
  const std::size_t bytes = element_size * n;
  std::vector<unsigned char> shuffled(bytes);
  const auto* in = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < element_size; ++j) shuffled[j * n + i] = in[i * element_size + j];
  }
  z_stream z{};
  if (deflateInit2(&z, settings.level, Z_DEFLATED, 15, 8, settings.strategy) != Z_OK) {
    throw std::runtime_error("zlib: deflateInit2 failed");
  }
  std::vector<unsigned char> out(deflateBound(&z, static_cast<uLong>(bytes)));
  z.next_in = shuffled.data();
  z.avail_in = static_cast<uInt>(bytes);
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);  // deflateBound makes one call enough
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("zlib: deflate did not finish");
  return out;
}

std::vector<unsigned char> inflateUnshuffle(const std::vector<unsigned char>& stream,
                                            std::size_t element_size, std::size_t n) {
  std::vector<unsigned char> shuffled(element_size * n);
  uLongf size = static_cast<uLongf>(shuffled.size());
  if (uncompress(shuffled.data(), &size, stream.data(), static_cast<uLong>(stream.size())) !=
          Z_OK ||
      size != shuffled.size()) {
    throw std::runtime_error("zlib: not a stream of that size");
  }
  std::vector<unsigned char> out(shuffled.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < element_size; ++j) out[i * element_size + j] = shuffled[j * n + i];
  }
  return out;
}

}  // namespace balance::data
