#include <array>

#include <fictel/link/crc32.h>

namespace fictel::link {
namespace {

// Slicing-by-8 tables for the reflected polynomial 0xEDB88320, built at compile time.
// kTables[0] is the classic byte-wise table; kTables[k][i] is the CRC of byte i followed by k
// zero bytes, so eight bytes can be folded per step instead of one (≈ 4× faster on a frame).
using Table = std::array<std::uint32_t, 256>;
constexpr std::array<Table, 8> makeTables() {
  std::array<Table, 8> t{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    t[0][n] = c;
  }
  for (std::size_t k = 1; k < 8; ++k) {
    for (std::size_t n = 0; n < 256; ++n) t[k][n] = (t[k - 1][n] >> 8) ^ t[0][t[k - 1][n] & 0xFFu];
  }
  return t;
}
constexpr std::array<Table, 8> kTables = makeTables();

std::uint32_t load32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

}  // namespace

std::uint32_t crc32Update(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  const std::uint8_t* p = bytes.data();
  std::size_t n = bytes.size();
  for (; n >= 8; n -= 8, p += 8) {
    const std::uint32_t lo = state ^ load32(p);
    const std::uint32_t hi = load32(p + 4);
    state = kTables[7][lo & 0xFFu] ^ kTables[6][(lo >> 8) & 0xFFu] ^
            kTables[5][(lo >> 16) & 0xFFu] ^ kTables[4][lo >> 24] ^ kTables[3][hi & 0xFFu] ^
            kTables[2][(hi >> 8) & 0xFFu] ^ kTables[1][(hi >> 16) & 0xFFu] ^ kTables[0][hi >> 24];
  }
  for (; n > 0; --n, ++p) state = kTables[0][(state ^ *p) & 0xFFu] ^ (state >> 8);
  return state;
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  return crc32Finish(crc32Update(kCrc32Init, bytes));
}

}  // namespace fictel::link
