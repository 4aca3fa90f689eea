#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include <fictel/link/freshness_monitor.h>

namespace fictel::link {
namespace {

MessageHeader header(std::uint64_t seq, double send_s) {
  MessageHeader h;
  h.sequence = seq;
  h.send_time_s = send_s;
  return h;
}

TEST(FreshnessParams, BadValuesAreNamed) {
  EXPECT_EQ(FreshnessParams{}.validate(), "");
  FreshnessParams p;
  p.silence_timeout_s = 0.0;
  EXPECT_NE(p.validate().find("silence_timeout_s"), std::string::npos);
  EXPECT_FALSE(FreshnessMonitor{}.configure(p).ok());
  p = FreshnessParams{};
  p.max_age_s = -1.0;
  EXPECT_NE(p.validate().find("max_age_s"), std::string::npos);
  p.max_age_s = std::nan("");
  EXPECT_NE(p.validate().find("max_age_s"), std::string::npos);
}

TEST(FreshnessMonitor, StaleUntilTheFirstMessage) {
  FreshnessMonitor m;
  ASSERT_TRUE(m.configure(FreshnessParams{}).ok());
  EXPECT_TRUE(m.stale(0.0));
  EXPECT_FALSE(m.hasAccepted());
  // Any sequence number is fine for the first message (the sender may have started earlier).
  EXPECT_EQ(m.offer(header(1234, 0.5), 0.52), FreshnessVerdict::kAccepted);
  EXPECT_FALSE(m.stale(0.52));
  EXPECT_EQ(m.lastSequence(), 1234u);
  EXPECT_NEAR(m.lastLatency(), 0.02, 1e-15);
}

TEST(FreshnessMonitor, RejectsDuplicatesAndOlderSequenceNumbers) {
  FreshnessMonitor m;
  ASSERT_TRUE(m.configure(FreshnessParams{}).ok());
  ASSERT_EQ(m.offer(header(10, 1.0), 1.01), FreshnessVerdict::kAccepted);
  EXPECT_EQ(m.offer(header(10, 1.0), 1.02), FreshnessVerdict::kDuplicate);
  EXPECT_EQ(m.offer(header(9, 0.999), 1.03), FreshnessVerdict::kOutOfOrder);
  EXPECT_EQ(m.offer(header(0, 0.0), 1.03), FreshnessVerdict::kOutOfOrder);
  // A rejected message does not refresh the stream.
  EXPECT_EQ(m.lastArrivalTime(), 1.01);
  EXPECT_EQ(m.offer(header(12, 1.002), 1.04), FreshnessVerdict::kAccepted);  // gap = loss: fine
  EXPECT_EQ(m.offer(header(11, 1.001), 1.05), FreshnessVerdict::kOutOfOrder);
  EXPECT_EQ(m.counters().accepted, 2u);
  EXPECT_EQ(m.counters().duplicates, 1u);
  EXPECT_EQ(m.counters().out_of_order, 3u);
}

TEST(FreshnessMonitor, AcceptedSequenceIsStrictlyIncreasingForAnyInput) {
  FreshnessMonitor m;
  ASSERT_TRUE(m.configure(FreshnessParams{}).ok());
  std::mt19937_64 rng(5);
  std::uint64_t last = 0;
  bool any = false;
  for (int i = 0; i < 20'000; ++i) {
    const std::uint64_t seq = rng() % 5000;
    if (m.offer(header(seq, 0.0), 0.0) == FreshnessVerdict::kAccepted) {
      if (any) {
        ASSERT_GT(seq, last);
      }
      last = seq;
      any = true;
    }
  }
  const FreshnessCounters& c = m.counters();
  EXPECT_EQ(c.accepted + c.duplicates + c.out_of_order, 20'000u);
}

TEST(FreshnessMonitor, SilenceTimeout) {
  FreshnessParams p;
  p.silence_timeout_s = 0.05;
  FreshnessMonitor m;
  ASSERT_TRUE(m.configure(p).ok());
  ASSERT_EQ(m.offer(header(1, 0.0), 0.125), FreshnessVerdict::kAccepted);
  EXPECT_FALSE(m.stale(0.125 + 0.05));  // exactly at the timeout: still fresh
  EXPECT_TRUE(m.stale(0.125 + 0.0501));
  EXPECT_TRUE(m.stale(std::nan("")));
  // Age is off by default: a message that travelled 10 s is still fresh on arrival.
  ASSERT_EQ(m.offer(header(2, 0.0), 10.0), FreshnessVerdict::kAccepted);
  EXPECT_FALSE(m.stale(10.01));
}

TEST(FreshnessMonitor, MaxAgeUsesTheSendTime) {
  FreshnessParams p;
  p.silence_timeout_s = 1.0;
  p.max_age_s = 0.2;
  FreshnessMonitor m;
  ASSERT_TRUE(m.configure(p).ok());
  ASSERT_EQ(m.offer(header(1, 1.0), 1.15), FreshnessVerdict::kAccepted);
  EXPECT_FALSE(m.stale(1.2));
  EXPECT_TRUE(m.stale(1.2001));  // 200 ms after sending, though only 50 ms after arrival
}

TEST(FreshnessMonitor, NonFiniteTimesAreRejectedAndResetForgets) {
  FreshnessMonitor m;
  ASSERT_TRUE(m.configure(FreshnessParams{}).ok());
  EXPECT_EQ(m.offer(header(1, std::nan("")), 0.0), FreshnessVerdict::kBadTime);
  EXPECT_EQ(m.offer(header(1, 0.0), INFINITY), FreshnessVerdict::kBadTime);
  EXPECT_FALSE(m.hasAccepted());
  ASSERT_EQ(m.offer(header(100, 0.0), 0.0), FreshnessVerdict::kAccepted);
  m.reset();  // e.g. the master restarted and counts from 0 again
  EXPECT_TRUE(m.stale(0.0));
  EXPECT_EQ(m.offer(header(0, 5.0), 5.0), FreshnessVerdict::kAccepted);
  EXPECT_EQ(m.counters().accepted, 1u);
}

}  // namespace
}  // namespace fictel::link
