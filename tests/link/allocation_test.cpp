// Proves the per-message paths allocate nothing after configure (tests/support/alloc_counter.h
// counts every heap call of this executable while a guard is armed).
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/channel.h>
#include <fictel/link/codec.h>
#include <fictel/link/latest_receiver.h>
#include <fictel/link/simulated_channel.h>

#include "alloc_counter.h"
#include "message_testing.h"

namespace fictel::link {
namespace {

using AllocationCounter = fictel::testing::AllocationGuard;

TEST(Allocation, TheCounterSeesAllocations) {
  long seen = 0;
  {
    AllocationCounter counter;
    std::vector<int> v(100);
    v[3] = 1;
    seen = counter.count() + v[3] - 1;  // use v so the allocation cannot be elided
  }
  EXPECT_GE(seen, 1);
}

TEST(Allocation, SendPollEncodeDecodeAfterConfigureAllocateNothing) {
  // Everything on: jitter, loss, duplicates, corruption, reordering, a small queue that
  // overflows (both policies), a rate limit on feedback.
  SimulatedChannelParams down;
  down.delay_s = 0.05;
  down.jitter = JitterModel::kTruncatedNormal;
  down.jitter_stddev_s = 0.01;
  down.jitter_bound_s = 0.03;
  down.loss_probability = 0.05;
  down.duplicate_probability = 0.1;
  down.corrupt_probability = 0.02;
  down.allow_reordering = true;
  down.capacity = 40;
  SimulatedChannelParams up = down;
  up.allow_reordering = false;
  up.max_rate_hz = 10.0;
  up.overflow = OverflowPolicy::kDropNewest;
  up.capacity = 0;
  SimulatedChannel down_wire;
  ASSERT_TRUE(down_wire.configure(down).ok());
  SimulatedChannel up_wire;
  ASSERT_TRUE(up_wire.configure(up).ok());
  Channel<Command> cmd_tx(down_wire);
  Channel<Command> cmd_rx(down_wire);
  Channel<Feedback> fb_tx(up_wire);
  Channel<Feedback> fb_rx(up_wire);
  LatestReceiver<Command> replica_in(cmd_rx);
  ASSERT_TRUE(replica_in.configure(FreshnessParams{}).ok());
  LatestReceiver<Feedback> master_in(fb_rx);
  ASSERT_TRUE(master_in.configure(FreshnessParams{}).ok());
  testing::MessageGenerator gen(41);
  std::vector<Command> commands;
  std::vector<Feedback> feedbacks;
  for (int i = 0; i < 64; ++i) {
    commands.push_back(gen.command());
    feedbacks.push_back(gen.feedback());
  }
  std::array<std::uint8_t, kMaxFrameBytes> buf{};

  long allocations = 0;
  std::uint64_t work = 0;
  {
    AllocationCounter counter;
    for (int k = 0; k < 20'000; ++k) {
      const double t = k * 1e-3;
      const auto i = static_cast<std::size_t>(k % 64);
      cmd_tx.publish(commands[i], t);
      work += static_cast<std::uint64_t>(replica_in.update(t));
      fb_tx.publish(feedbacks[i], t);
      work += static_cast<std::uint64_t>(master_in.update(t));
      const EncodeResult enc = encode(commands[i], buf);
      Command back;
      work += decode(std::span(buf.data(), enc.size), back).ok();
      work += replica_in.stale(t);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(work, 20'000u);
  EXPECT_GT(down_wire.counters().dropped_overflow, 0u);  // the overflow path ran too
  EXPECT_GT(cmd_rx.counters().rejected_malformed, 0u);   // and the rejection path
}

}  // namespace
}  // namespace fictel::link

namespace fictel::link {
namespace {

// The console's live link: a delay changed online keeps what is in flight, applies to what is sent
// next, allocates nothing, and is refused beyond what the queue was sized for.
TEST(SimulatedChannelRetune, ANewDelayAppliesToWhatIsSentNextWithoutAllocating) {
  SimulatedChannelParams p;
  p.delay_s = 0.05;
  SimulatedChannelParams longest = p;
  longest.delay_s = 1.0;
  p.capacity = longest.effectiveCapacity();  // sized for up to 1 s
  SimulatedChannel ch;
  ASSERT_TRUE(ch.configure(p).ok());
  const std::vector<std::uint8_t> a = {1, 2, 3}, b = {4, 5, 6};
  std::vector<std::uint8_t> out(64);
  Delivery d;
  SimulatedChannelParams slower = p;
  slower.delay_s = 0.5;
  slower.loss_probability = 0.0;
  {
    AllocationCounter counter;
    ASSERT_EQ(ch.send(a, 0.0), SendResult::kQueued);
    ASSERT_TRUE(ch.retune(slower).ok());
    ASSERT_EQ(ch.send(b, 0.01), SendResult::kQueued);
    EXPECT_TRUE(ch.poll(0.06, out, d));  // sent before the change: 50 ms
    EXPECT_EQ(out[0], 1);
    EXPECT_FALSE(ch.poll(0.4, out, d));  // sent after: 500 ms
    EXPECT_TRUE(ch.poll(0.52, out, d));
    EXPECT_EQ(out[0], 4);
    EXPECT_EQ(counter.count(), 0u);
  }
  EXPECT_EQ(ch.counters().delivered, 2u);  // the counters went on
  SimulatedChannelParams too_slow = p;
  too_slow.delay_s = 5.0;
  const Status s = ch.retune(too_slow);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("delay_s"), std::string::npos) << s.message();
  EXPECT_DOUBLE_EQ(ch.params().delay_s, 0.5);  // unchanged
  SimulatedChannelParams bad = p;
  bad.loss_probability = 2.0;
  EXPECT_FALSE(ch.retune(bad).ok());
}

}  // namespace
}  // namespace fictel::link
