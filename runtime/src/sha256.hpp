#pragma once
// SHA-256 (FIPS 180-4), streamed, as 64 lowercase hex digits: the fingerprint of the case and grid
// files embedded in a table (checked on --resume), and the digest of a whole table file stored
// in its user block (checked on open). Standard library only.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace propload::rt {

class Sha256 {
  public:
    void update(const unsigned char* data, std::size_t size);
    std::string hex_digest(); // ends the message

  private:
    void compress(const unsigned char* block);
    std::array<std::uint32_t, 8> state_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                        0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    std::array<unsigned char, 64> pending_{};
    std::size_t pending_size_ = 0;
    std::uint64_t length_ = 0; // bytes
};

std::string sha256_hex(std::string_view data);

} // namespace propload::rt
