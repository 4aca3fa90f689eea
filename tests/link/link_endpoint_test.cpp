// Typed endpoints, the sample-and-hold receiver and a master ⇄ replica loop over simulated
// channels.
#include <cstdio>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/channel.h>
#include <fictel/link/latest_receiver.h>
#include <fictel/link/message_conversions.h>
#include <fictel/link/simulated_channel.h>

#include "message_testing.h"

namespace fictel::link {
namespace {

using testing::firstDifference;
using testing::MessageGenerator;

TEST(Channel, MessagesArriveIntactAndStampedInOrder) {
  SimulatedChannelParams p;
  p.delay_s = 0.02;
  SimulatedChannel wire;
  ASSERT_TRUE(wire.configure(p).ok());
  Channel<Command> tx(wire);
  Channel<Command> rx(wire);
  MessageGenerator gen(31);
  std::vector<Command> sent;
  std::vector<Command> got;
  for (int k = 0; k < 500; ++k) {
    const double t = k * 1e-3;
    Command c = gen.command();
    ASSERT_EQ(tx.publish(c, t), SendResult::kQueued);
    c.header.sequence = static_cast<std::uint64_t>(k);
    c.header.send_time_s = t;
    sent.push_back(c);
    Command in;
    double arrival = 0.0;
    while (rx.poll(t, in, &arrival)) {
      EXPECT_NEAR(arrival - in.header.send_time_s, 0.02, 1e-12);
      got.push_back(in);
    }
  }
  EXPECT_GE(wire.inFlight(), 19u);  // the last 20 ms are still on the way
  Command in;
  while (rx.poll(1.0, in)) got.push_back(in);
  ASSERT_EQ(got.size(), 500u);
  for (std::size_t i = 0; i < got.size(); ++i) ASSERT_EQ(firstDifference(sent[i], got[i]), "");
  EXPECT_EQ(tx.nextSequence(), 500u);
}

TEST(Channel, InvalidMessagesAreNotSent) {
  SimulatedChannel wire;
  Channel<Command> tx(wire);
  Command c;
  c.k_h = 2.0;
  EXPECT_EQ(tx.publish(c, 0.0), SendResult::kInvalidMessage);
  EXPECT_STREQ(tx.lastEncodeError().field, "command.k_h");
  EXPECT_EQ(wire.counters().sent, 0u);
  EXPECT_EQ(tx.nextSequence(), 0u);  // no sequence number burnt
}

TEST(Channel, EveryCorruptedFrameIsRejectedAndCounted) {
  SimulatedChannelParams p;
  p.delay_s = 0.005;
  p.corrupt_probability = 0.2;
  p.seed = 32;
  SimulatedChannel wire;
  ASSERT_TRUE(wire.configure(p).ok());
  Channel<Command> tx(wire);
  Channel<Command> rx(wire);
  MessageGenerator gen(33);
  std::map<std::uint64_t, Command> sent;
  std::uint64_t good = 0;
  for (int k = 0; k < 10'000; ++k) {
    const double t = k * 1e-3;
    const Command c = gen.command();
    ASSERT_EQ(tx.publish(c, t), SendResult::kQueued);
    Command stamped = c;
    stamped.header.sequence = static_cast<std::uint64_t>(k);
    stamped.header.send_time_s = t;
    sent[stamped.header.sequence] = stamped;
    Command in;
    while (rx.poll(t + 1e-9, in)) {
      ++good;
      ASSERT_EQ(firstDifference(sent.at(in.header.sequence), in), "");  // never a damaged one
    }
  }
  const ChannelCounters c = rx.counters();
  std::printf("corruption: %llu corrupted, %llu rejected, %llu good of %llu delivered\n",
              static_cast<unsigned long long>(c.corrupted),
              static_cast<unsigned long long>(c.rejected_malformed),
              static_cast<unsigned long long>(good), static_cast<unsigned long long>(c.delivered));
  EXPECT_GT(c.corrupted, 1500u);
  EXPECT_EQ(c.rejected_malformed, c.corrupted);
  EXPECT_EQ(good + c.rejected_malformed, c.delivered);
  EXPECT_FALSE(rx.lastDecodeError().ok());
}

TEST(Channel, DuplicatesCarryTheSameSequenceAndTheMonitorRejectsThem) {
  for (const bool reorder : {false, true}) {
    SimulatedChannelParams p;
    p.delay_s = 0.01;
    p.jitter = JitterModel::kUniform;
    p.jitter_bound_s = 0.005;
    p.duplicate_probability = 0.3;
    p.allow_reordering = reorder;
    p.seed = 34;
    SimulatedChannel wire;
    ASSERT_TRUE(wire.configure(p).ok());
    Channel<Command> tx(wire);
    Channel<Command> rx(wire);
    FreshnessMonitor monitor;
    ASSERT_TRUE(monitor.configure(FreshnessParams{}).ok());
    std::map<std::uint64_t, int> copies;
    std::uint64_t accepted_last = 0;
    std::uint64_t accepted = 0;
    for (int k = 0; k < 5000; ++k) {
      const double t = k * 1e-3;
      ASSERT_EQ(tx.publish(Command{}, t), SendResult::kQueued);
      Command in;
      double arrival = 0.0;
      while (rx.poll(t, in, &arrival)) {
        ++copies[in.header.sequence];
        if (monitor.offer(in.header, arrival) == FreshnessVerdict::kAccepted) {
          if (accepted > 0) {
            ASSERT_GT(in.header.sequence, accepted_last);
          }
          accepted_last = in.header.sequence;
          ++accepted;
        }
      }
    }
    Command in;
    while (rx.poll(10.0, in)) {
      ++copies[in.header.sequence];
      monitor.offer(in.header, 10.0);
    }
    const ChannelCounters c = rx.counters();
    std::uint64_t seen_twice = 0;
    for (const auto& [seq, n] : copies) {
      ASSERT_LE(n, 2);
      seen_twice += n == 2;
    }
    const FreshnessCounters& f = monitor.counters();
    EXPECT_GT(c.duplicated, 1000u);
    EXPECT_EQ(seen_twice, c.duplicated);  // a duplicate is the same message: same sequence
    EXPECT_EQ(f.accepted + f.duplicates + f.out_of_order, c.delivered);
    if (!reorder) {
      // FIFO: each copy arrives right behind its original.
      EXPECT_EQ(f.duplicates, c.duplicated);
      EXPECT_EQ(f.out_of_order, 0u);
      EXPECT_EQ(f.accepted, copies.size());
    } else {
      EXPECT_GT(f.out_of_order, 0u);
    }
  }
}

TEST(LatestReceiver, HoldsTheLastFeedbackBetweenTenHertzSamples) {
  SimulatedChannelParams p;
  p.delay_s = 0.03;
  p.max_rate_hz = 10.0;
  SimulatedChannel wire;
  ASSERT_TRUE(wire.configure(p).ok());
  Channel<Feedback> tx(wire);
  Channel<Feedback> rx_ch(wire);
  FreshnessParams fp;
  fp.silence_timeout_s = 0.25;  // 2.5 feedback periods
  LatestReceiver<Feedback> rx(rx_ch);
  ASSERT_TRUE(rx.configure(fp).ok());
  EXPECT_TRUE(rx.stale(0.0));
  int changes = 0;
  double last_change = -1.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * 1e-3;
    Feedback fb;
    fb.arms[0].h_e_W[2] = -static_cast<double>(k + 1);  // the replica's latest measurement
    tx.publish(fb, t);                                  // every tick; the channel keeps 10 Hz
    const double before = rx.latest().arms[0].h_e_W[2];
    if (rx.update(t) > 0) {
      ++changes;
      EXPECT_NE(rx.latest().arms[0].h_e_W[2], before);
      if (last_change >= 0.0) {
        EXPECT_NEAR(t - last_change, 0.1, 1e-3 + 1e-9);
      }
      last_change = t;
    } else {
      EXPECT_EQ(rx.latest().arms[0].h_e_W[2], before);  // held
    }
    if (t > 0.04) {
      EXPECT_FALSE(rx.stale(t)) << t;
    }
  }
  EXPECT_EQ(changes, 30);
  EXPECT_TRUE(rx.stale(3.0 + 0.3));  // the replica went quiet
}

TEST(Link, MasterMeasuresTheRoundTripThroughTheFeedbackEcho) {
  // Master → replica commands at 1 kHz over 50 ms; replica → master feedback at 10 Hz over
  // 50 ms. The replica echoes the last command it applied; the master reads the round trip.
  SimulatedChannelParams down;
  down.delay_s = 0.05;
  SimulatedChannelParams up = down;
  up.max_rate_hz = 10.0;
  SimulatedChannel down_wire;
  ASSERT_TRUE(down_wire.configure(down).ok());
  SimulatedChannel up_wire;
  ASSERT_TRUE(up_wire.configure(up).ok());
  Channel<Command> cmd_tx(down_wire);
  Channel<Command> cmd_rx_ch(down_wire);
  Channel<Feedback> fb_tx(up_wire);
  Channel<Feedback> fb_rx_ch(up_wire);
  LatestReceiver<Command> replica_in(cmd_rx_ch);
  ASSERT_TRUE(replica_in.configure(FreshnessParams{}).ok());
  FreshnessParams fb_fresh;
  fb_fresh.silence_timeout_s = 0.3;
  LatestReceiver<Feedback> master_in(fb_rx_ch);
  ASSERT_TRUE(master_in.configure(fb_fresh).ok());

  std::vector<double> rtts;
  int replica_stale_ticks = 0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * 1e-3;
    // Master.
    Command c;
    c.operator_state = OperatorState::kEnabled;
    c.k_h = 0.5;
    setDesiredPose(c.arms[0], math::Pose{Vec3(0.4, 0.0, 0.3 + 1e-5 * k), Quat::Identity()});
    ASSERT_EQ(cmd_tx.publish(c, t), SendResult::kQueued);
    if (master_in.update(t) > 0 && (master_in.latest().status & kReplicaCommandReceived)) {
      rtts.push_back(t - master_in.latest().last_command_send_time_s);
    }
    // Replica.
    replica_in.update(t);
    replica_stale_ticks += replica_in.stale(t);
    Feedback fb;
    if (replica_in.hasMessage()) {
      fb.status |= kReplicaCommandReceived;
      fb.last_command_sequence = replica_in.latest().header.sequence;
      fb.last_command_send_time_s = replica_in.latest().header.send_time_s;
      setMeasuredPose(fb.arms[0], desiredPose(replica_in.latest().arms[0]));
    }
    if (replica_in.stale(t)) fb.status |= kReplicaWatchdogHolding;
    fb_tx.publish(fb, t);
  }
  ASSERT_GT(rtts.size(), 45u);
  for (const double rtt : rtts) {
    // 2 × 50 ms, plus at most one 1 ms tick on each side where an arrival falls between polls.
    ASSERT_GE(rtt, 0.1 - 1e-9);
    ASSERT_LE(rtt, 0.1 + 2e-3 + 1e-9);
  }
  EXPECT_NEAR(replica_stale_ticks, 50, 1);  // only until the first command arrived
  EXPECT_EQ(master_in.latest().status & kReplicaWatchdogHolding, 0u);
}

}  // namespace
}  // namespace fictel::link
