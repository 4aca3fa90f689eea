#include <array>

#include <fictel/link/crc32.h>

namespace fictel::link {
namespace {

// Byte-wise table for the reflected polynomial 0xEDB88320, built at compile time.
constexpr std::array<std::uint32_t, 256> makeTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    table[n] = c;
  }
  return table;
}
constexpr std::array<std::uint32_t, 256> kTable = makeTable();

}  // namespace

std::uint32_t crc32Update(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t b : bytes) state = kTable[(state ^ b) & 0xFFu] ^ (state >> 8);
  return state;
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  return crc32Finish(crc32Update(kCrc32Init, bytes));
}

}  // namespace fictel::link
