// SHA-256 (FIPS 180-4), used for the corpus version: a content hash that every report records so
// two results sets can be compared only when they were computed from the same scenario files.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace smoothbench {

/// Incremental SHA-256: update() with any number of byte strings, then digest() once.
class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  /// The 32-byte digest; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> digest();
  /// digest() as 64 lower-case hex characters.
  std::string hexDigest();

 private:
  void processBlock(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

/// SHA-256 of `bytes` as 64 hex characters.
std::string sha256Hex(std::string_view bytes);

}  // namespace smoothbench
