#pragma once
// SHA-256 (OpenSSL's EVP interface): protocol texts in the provenance, the state hash of a
// simulated trial.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace balance::data {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(const void* bytes, std::size_t n);
  // Lowercase hex of the digest; the object may not be updated afterwards.
  std::string hex();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::string sha256Hex(std::string_view text);

}  // namespace balance::data
