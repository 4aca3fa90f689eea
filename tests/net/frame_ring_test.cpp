#include <array>
#include <cstdint>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/net/frame_ring.h>

namespace fictel::net {
namespace {

using Ring = FrameRing<8, 16>;

TEST(FrameRing, KeepsOrderAndRefusesWhenFull) {
  Ring ring;
  for (std::uint8_t i = 0; i < 8; ++i) {
    const std::array<std::uint8_t, 2> b{i, static_cast<std::uint8_t>(i + 1)};
    EXPECT_TRUE(ring.push(b, 0.5 * i));
  }
  const std::array<std::uint8_t, 1> extra{99};
  EXPECT_FALSE(ring.push(extra, 9.0)) << "full: the newest is refused";
  std::array<std::uint8_t, 16> out{};
  for (std::uint8_t i = 0; i < 8; ++i) {
    std::size_t size = 0;
    double stamp = 0.0;
    bool too_big = true;
    ASSERT_TRUE(ring.pop(out, size, stamp, too_big));
    EXPECT_FALSE(too_big);
    EXPECT_EQ(size, 2u);
    EXPECT_EQ(out[0], i);
    EXPECT_EQ(out[1], i + 1);
    EXPECT_DOUBLE_EQ(stamp, 0.5 * i);
  }
  std::size_t size = 0;
  double stamp = 0.0;
  bool too_big = false;
  EXPECT_FALSE(ring.pop(out, size, stamp, too_big));
  EXPECT_TRUE(ring.empty());
}

TEST(FrameRing, RefusesADatagramLargerThanASlotAndReportsOneLargerThanTheReader) {
  Ring ring;
  std::array<std::uint8_t, 17> big{};
  EXPECT_FALSE(ring.push(big, 0.0));
  std::array<std::uint8_t, 12> fits{};
  fits[11] = 7;
  ASSERT_TRUE(ring.push(fits, 1.0));
  std::array<std::uint8_t, 4> small_out{};
  std::size_t size = 1;
  double stamp = 0.0;
  bool too_big = false;
  ASSERT_TRUE(ring.pop(small_out, size, stamp, too_big));
  EXPECT_TRUE(too_big);
  EXPECT_EQ(size, 0u);
  EXPECT_TRUE(ring.empty()) << "consumed, not stuck at the head";
}

TEST(FrameRing, OneProducerOneConsumerThreadLoseNothingAndKeepOrder) {
  // The producer retries when full: every one of N frames arrives once, in order, intact.
  FrameRing<64, 16> ring;
  constexpr std::uint32_t kN = 200000;
  std::thread producer([&] {
    for (std::uint32_t i = 0; i < kN; ++i) {
      std::array<std::uint8_t, 8> b{};
      for (int k = 0; k < 4; ++k) b[k] = static_cast<std::uint8_t>(i >> (8 * k));
      for (int k = 4; k < 8; ++k) b[k] = static_cast<std::uint8_t>(b[k - 4] ^ 0x5A);
      while (!ring.push(b, static_cast<double>(i))) std::this_thread::yield();
    }
  });
  std::uint32_t expected = 0;
  std::uint32_t corrupted = 0;
  std::array<std::uint8_t, 16> out{};
  while (expected < kN) {
    std::size_t size = 0;
    double stamp = 0.0;
    bool too_big = false;
    if (!ring.pop(out, size, stamp, too_big)) {
      std::this_thread::yield();
      continue;
    }
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(out[k]) << (8 * k);
    bool intact = size == 8 && stamp == static_cast<double>(v);
    for (int k = 4; k < 8; ++k) intact = intact && out[k] == (out[k - 4] ^ 0x5A);
    if (!intact || v != expected) ++corrupted;
    ++expected;
  }
  producer.join();
  EXPECT_EQ(corrupted, 0u);
  EXPECT_TRUE(ring.empty());
}

}  // namespace
}  // namespace fictel::net
