// The console's two hand-offs between the 1 kHz loop and the web server's thread.
#include <atomic>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>

#include <fictel/console/latest_slot.h>
#include <fictel/console/spsc_queue.h>

namespace fictel::console {
namespace {

// A value whose fields must always agree: a torn read would mix two writes.
struct Stamp {
  std::uint64_t a = 0, b = 0, c = 0;
  char pad[200] = {};
};

TEST(ConsoleLatestSlot, TakesOnlyWhatIsNewAndTheNewest) {
  LatestSlot<Stamp> slot;
  Stamp out;
  EXPECT_FALSE(slot.take(out));
  for (std::uint64_t i = 1; i <= 3; ++i) slot.write(Stamp{i, i, i});
  ASSERT_TRUE(slot.take(out));
  EXPECT_EQ(out.a, 3u);  // the two older writes were overwritten, not queued
  EXPECT_FALSE(slot.take(out));
  slot.write(Stamp{4, 4, 4});
  ASSERT_TRUE(slot.take(out));
  EXPECT_EQ(out.a, 4u);
}

TEST(ConsoleLatestSlot, AReaderOnAnotherThreadSeesWholeValuesInOrder) {
  LatestSlot<Stamp> slot;
  constexpr std::uint64_t kWrites = 200000;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= kWrites; ++i) slot.write(Stamp{i, i * 3, i * 7});
    done = true;
  });
  std::uint64_t last = 0, taken = 0;
  Stamp s;
  for (;;) {
    const bool finished = done.load();  // read before the take: then nothing newer can follow
    if (!slot.take(s)) {
      if (finished) break;
      continue;
    }
    ASSERT_EQ(s.b, 3 * s.a) << "torn value";
    ASSERT_EQ(s.c, 7 * s.a) << "torn value";
    ASSERT_GT(s.a, last) << "an older value after a newer one";
    last = s.a;
    ++taken;
  }
  writer.join();
  EXPECT_EQ(last, kWrites);  // the last write is always seen
  EXPECT_GT(taken, 0u);
}

TEST(ConsoleSpscQueue, RefusesWhenFullAndKeepsOrder) {
  SpscQueue<int, 4> q;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.push(i));
  EXPECT_FALSE(q.push(4));
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(q.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(q.pop(v));
}

TEST(ConsoleSpscQueue, CarriesEveryAcceptedValueAcrossThreadsInOrder) {
  SpscQueue<std::uint64_t, 64> q;
  constexpr std::uint64_t kValues = 300000;
  std::uint64_t refused = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kValues;) {
      if (q.push(i)) {
        ++i;
      } else {
        ++refused;
      }
    }
  });
  std::uint64_t expected = 0, v = 0;
  while (expected < kValues) {
    if (q.pop(v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  }
  producer.join();
  EXPECT_EQ(expected, kValues);
}

}  // namespace
}  // namespace fictel::console
