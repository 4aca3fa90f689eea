// CRC-32 (the IEEE 802.3 / zlib polynomial, reflected, init and final XOR 0xFFFFFFFF). Detects
// every error of up to 3 flipped bits and every burst up to 32 bits in frames of our size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace fictel::link {

/// CRC-32 of `bytes`. crc32("123456789") == 0xCBF43926 (the standard check value).
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

/// Incremental form: start with kCrc32Init, feed chunks, finish with crc32Finish.
inline constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFu;
std::uint32_t crc32Update(std::uint32_t state, std::span<const std::uint8_t> bytes);
inline std::uint32_t crc32Finish(std::uint32_t state) {
  return state ^ 0xFFFFFFFFu;
}

}  // namespace fictel::link
