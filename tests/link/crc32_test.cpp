#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/crc32.h>

namespace fictel::link {
namespace {

// Bit-at-a-time CRC straight from the definition (reflected polynomial division), as an
// independent check of the table-driven implementation.
std::uint32_t crc32BitWise(const std::vector<std::uint8_t>& data) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (const std::uint8_t b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Crc32, StandardCheckValue) {
  const char* check = "123456789";
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(check), 9);
  EXPECT_EQ(crc32(bytes), 0xCBF43926u);
  EXPECT_EQ(crc32({}), 0u);
}

TEST(Crc32, TableMatchesBitWiseDefinitionAndIncrementalMatchesOneShot) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> data(rng() % 600);
    for (auto& b : data) b = static_cast<std::uint8_t>(rng());
    const std::uint32_t expected = crc32BitWise(data);
    ASSERT_EQ(crc32(data), expected);
    const std::size_t cut = data.empty() ? 0 : rng() % data.size();
    const std::span<const std::uint8_t> all(data);
    const std::uint32_t inc =
        crc32Finish(crc32Update(crc32Update(kCrc32Init, all.first(cut)), all.subspan(cut)));
    ASSERT_EQ(inc, expected);
  }
}

TEST(Crc32, DetectsEverySingleAndDoubleBitErrorOfAFrameSizedBuffer) {
  // Exhaustive over all 1- and 2-bit error patterns of a 64-byte buffer (~130 000 patterns), and
  // over 1-bit patterns of a 400-byte one (the frame size is 368 bytes).
  std::mt19937_64 rng(2);
  std::vector<std::uint8_t> data(64);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  const std::uint32_t good = crc32(data);
  const std::size_t bits = data.size() * 8;
  for (std::size_t i = 0; i < bits; ++i) {
    data[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
    ASSERT_NE(crc32(data), good) << i;
    for (std::size_t j = i + 1; j < bits; ++j) {
      data[j / 8] ^= static_cast<std::uint8_t>(1u << (j % 8));
      ASSERT_NE(crc32(data), good) << i << "," << j;
      data[j / 8] ^= static_cast<std::uint8_t>(1u << (j % 8));
    }
    data[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
  }
  std::vector<std::uint8_t> big(400);
  for (auto& b : big) b = static_cast<std::uint8_t>(rng());
  const std::uint32_t good_big = crc32(big);
  for (std::size_t i = 0; i < big.size() * 8; ++i) {
    big[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
    ASSERT_NE(crc32(big), good_big) << i;
    big[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
  }
}

}  // namespace
}  // namespace fictel::link
