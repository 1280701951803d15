// SHA-256 (FIPS 180-4), for the checksums with which a checkpoint vouches for the files of its
// run folder. Written out here: the engine depends on no crypto library.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace leggen {

class Sha256 {
 public:
  Sha256();
  void add(std::string_view bytes);
  /// The digest as 64 lowercase hex digits. Ends the hash: add() is not allowed after it.
  std::string hex();

 private:
  void compress(const std::uint8_t* block);
  std::array<std::uint32_t, 8> m_state;
  std::array<std::uint8_t, 64> m_block{};
  std::size_t m_used = 0;      // bytes in m_block
  std::uint64_t m_length = 0;  // bytes added in all
};

/// SHA-256 of `bytes` as hex.
std::string sha256Hex(std::string_view bytes);
/// SHA-256 of the first `size` bytes of the file at `path`, as hex; empty when the file cannot
/// be read or is shorter.
std::string sha256OfFile(const std::string& path, std::uintmax_t size);

}  // namespace leggen
