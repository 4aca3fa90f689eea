// The DDS transport over this machine's loopback: real participants, sockets and I/O threads.
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fictel/link/channel.h>
#include <fictel/link/messages.h>
#include <fictel/net/dds_channel.h>

#include "../link/message_testing.h"
#include "alloc_counter.h"

namespace fictel::net {
namespace {

// Loopback, unicast discovery, and topics no other test (or run) of this machine uses.
DdsConfig loopback(const char* test) {
  DdsConfig c;
  c.interface = "lo";
  c.peers = {"127.0.0.1"};
  c.topic_prefix = std::string("test_") + test + "_" + std::to_string(::getpid());
  c.liveliness_lease_s = 0.2;
  return c;
}

template <class Pred>
bool waitFor(Pred pred, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

struct Pair {
  std::unique_ptr<DdsParticipant> a, b;
  std::unique_ptr<DdsChannel> tx, rx;
};

Pair openPair(const char* test, double deadline_s = 0.0) {
  Pair p;
  NodeClock clock;
  const DdsConfig c = loopback(test);
  EXPECT_TRUE(DdsParticipant::create(c, p.a).ok());
  EXPECT_TRUE(DdsParticipant::create(c, p.b).ok());
  Status s = DdsChannel::open(*p.a, {"command", DdsRole::kWriter, deadline_s}, clock, p.tx);
  EXPECT_TRUE(s.ok()) << s.message();
  s = DdsChannel::open(*p.b, {"command", DdsRole::kReader, deadline_s}, clock, p.rx);
  EXPECT_TRUE(s.ok()) << s.message();
  return p;
}

TEST(DdsChannel, CommandsArriveIntactInOrderWithTheirTopicName) {
  Pair p = openPair("intact");
  ASSERT_TRUE(p.tx && p.rx);
  EXPECT_EQ(p.rx->topic(), "rt/" + loopback("intact").topic_prefix + "/command");
  ASSERT_TRUE(waitFor([&] { return p.rx->matched() > 0 && p.rx->peerAlive(); }, 10.0))
      << "discovery on loopback";

  link::Channel<link::Command> tx(*p.tx), rx(*p.rx);
  NodeClock clock;
  constexpr int kN = 300;
  int received = 0, out_of_order = 0, different = 0;
  std::uint64_t last_seq = 0;
  link::Command sent{};
  const auto take = [&] {
    link::Command got{};
    double arrival = 0.0;
    while (rx.poll(clock.now(), got, &arrival)) {
      ++received;
      if (received > 1 && got.header.sequence <= last_seq) ++out_of_order;
      last_seq = got.header.sequence;
      link::Command expect = sent;  // the fields of message number `sequence`
      const auto k = static_cast<int>(got.header.sequence);
      expect.k_h = 0.001 * k;
      expect.arms[0].p_W_ee_d = {0.4 + 1e-4 * k, -0.1, 0.3};
      expect.header = got.header;
      if (!link::testing::firstDifference(expect, got).empty()) ++different;
      EXPECT_GE(arrival, got.header.send_time_s) << "same clock: it cannot arrive before it left";
    }
  };
  for (int i = 0; i < kN; ++i) {
    sent.k_h = 0.001 * i;
    sent.arms[0].p_W_ee_d = {0.4 + 1e-4 * i, -0.1, 0.3};
    ASSERT_EQ(tx.publish(sent, clock.now()), link::SendResult::kQueued);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    take();
  }
  // Keep-last 1: a sample not yet taken when the next one arrives is replaced, so how many arrive
  // depends on how often the I/O thread gets a core (on an idle loopback nearly all; 144 of 300
  // were seen with a build on both cores). What keep-last promises is that the newest one is
  // never lost: it arrives.
  EXPECT_TRUE(waitFor(
      [&] {
        take();
        return last_seq == static_cast<std::uint64_t>(kN - 1);
      },
      5.0))
      << "the last command never arrived (newest: " << last_seq << ")";
  EXPECT_GE(received, kN / 10);
  EXPECT_EQ(out_of_order, 0);
  EXPECT_EQ(different, 0);
  EXPECT_EQ(rx.counters().rejected_malformed, 0u);
  EXPECT_EQ(tx.counters().sent, static_cast<std::uint64_t>(kN));
}

TEST(DdsChannel, TheReaderSeesTheWriterGoAndComeBackThroughLiveliness) {
  Pair p = openPair("liveliness");
  ASSERT_TRUE(waitFor([&] { return p.rx->peerAlive(); }, 10.0));
  p.tx.reset();  // the writer goes: unregistered at once, or its lease (0.2 s) runs out
  EXPECT_TRUE(waitFor([&] { return !p.rx->peerAlive(); }, 2.0));
  NodeClock clock;
  ASSERT_TRUE(DdsChannel::open(*p.a, {"command", DdsRole::kWriter, 0.0}, clock, p.tx).ok());
  EXPECT_TRUE(waitFor([&] { return p.rx->peerAlive(); }, 10.0));
}

TEST(DdsChannel, AReaderCountsDeadlineMissesWhileTheWriterIsSilent) {
  Pair p = openPair("deadline", 0.01);
  ASSERT_TRUE(waitFor([&] { return p.rx->matched() > 0; }, 10.0));
  link::Channel<link::Command> tx(*p.tx);
  NodeClock clock;
  ASSERT_EQ(tx.publish(link::Command{}, clock.now()), link::SendResult::kQueued);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // 20 deadlines of silence
  EXPECT_GE(p.rx->deadlineMisses(), 5u);
  EXPECT_TRUE(p.rx->overdue());
  ASSERT_EQ(tx.publish(link::Command{}, clock.now()), link::SendResult::kQueued);
  EXPECT_TRUE(waitFor([&] { return !p.rx->overdue(); }, 2.0)) << "a sample clears it";
}

TEST(DdsChannel, SendAndPollOnTheLoopsThreadAllocateNothing) {
  Pair p = openPair("alloc");
  ASSERT_TRUE(waitFor([&] { return p.rx->matched() > 0; }, 10.0));
  link::Channel<link::Command> tx(*p.tx), rx(*p.rx);
  NodeClock clock;
  link::Command got{};
  // Warm up (first-use paths), then count this thread's allocations only: the I/O threads
  // allocate inside DDS, the loop must not.
  for (int i = 0; i < 20; ++i) {
    (void)tx.publish(link::Command{}, clock.now());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    while (rx.poll(clock.now(), got)) {
    }
  }
  // The topic keeps the last sample only, so each send waits for its arrival (as a loop that
  // polls every cycle would see it): on a loaded machine a fixed pause would lose samples to the
  // scheduler, not to the path under test.
  int received = 0;
  const std::size_t before = fictel::testing::threadAllocationCount();
  for (int i = 0; i < 200; ++i) {
    (void)tx.publish(link::Command{}, clock.now());
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
    bool arrived = false;
    while (!arrived && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      while (rx.poll(clock.now(), got)) arrived = true;
    }
    received += arrived ? 1 : 0;
    (void)rx.counters();
    (void)rx.peerAlive();
  }
  const std::size_t allocations = fictel::testing::threadAllocationCount() - before;
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(received, 150);
}

TEST(DdsChannel, BadChannelNamesAndParticipantsAreRefusedNamingTheField) {
  DdsConfig c = loopback("bad");
  c.peers = {"not a host"};
  std::unique_ptr<DdsParticipant> p;
  const Status s = DdsParticipant::create(c, p);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("dds.peers[0]"), std::string::npos) << s.message();
  ASSERT_TRUE(DdsParticipant::create(loopback("bad"), p).ok());
  std::unique_ptr<DdsChannel> ch;
  NodeClock clock;
  EXPECT_FALSE(DdsChannel::open(*p, {"com mand", DdsRole::kWriter, 0.0}, clock, ch).ok());
  EXPECT_FALSE(DdsChannel::open(*p, {"command", DdsRole::kWriter, -1.0}, clock, ch).ok());
  EXPECT_EQ(ch, nullptr);
}

}  // namespace
}  // namespace fictel::net
