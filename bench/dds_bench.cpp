// The link over DDS on this machine's loopback (net/dds_channel.h):
//   dds_loopback_latency  a frame's trip from send() in one process to its take by the reader's
//                         I/O thread in another (the ring, the writer thread's wake, Cyclone,
//                         the UDP loopback, the reader's waitset), 1 kHz as the commands go;
//                         steady_clock is one clock for both processes of a host.
//   replica_link_dds      what DDS adds to the replica's 1 kHz cycle: draining and decoding the
//                         commands that arrived, the watchdog, encoding and queueing the
//                         feedback.
//   replica_cycle_dds     the replica's cycle with DDS in the loop: that link work and the
//                         controller of replica_cycle_1arm (models, MA, IC), once per 1 ms as on
//                         the robot, so caches are as cold as there (budget: replica_cycle_1arm
//                         + 20 µs at p99).
#include <array>
#include <chrono>
#include <cstring>
#include <memory>
#include <signal.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <fictel/link/channel.h>
#include <fictel/link/messages.h>
#include <fictel/net/dds_channel.h>
#include <fictel/scenarios/link_ends.h>

#include "latency_stats.h"
#include "must_succeed.h"
#include "one_arm_replica.h"

namespace fictel::bench {
namespace {

net::DdsConfig loopback(const std::string& prefix) {
  net::DdsConfig c;
  c.interface = "lo";
  c.peers = {"127.0.0.1"};
  c.topic_prefix = prefix;
  return c;
}

std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The other process: publishes a stamped frame every 1 ms until its parent is gone.
[[noreturn]] void publishStamps(const std::string& prefix, pid_t parent) {
  std::unique_ptr<net::DdsParticipant> p;
  std::unique_ptr<net::DdsChannel> tx;
  const net::NodeClock clock;
  if (!net::DdsParticipant::create(loopback(prefix), p).ok() ||
      !net::DdsChannel::open(*p, {.name = "stamps", .role = net::DdsRole::kWriter}, clock, tx)
           .ok()) {
    _exit(1);
  }
  std::array<std::uint8_t, 64> frame{};
  for (int k = 0; k < 600000 && getppid() == parent; ++k) {
    const std::int64_t ns = steadyNs();
    std::memcpy(frame.data(), &ns, sizeof ns);
    (void)tx->send(frame, clock.now());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  tx.reset();
  p.reset();
  _exit(0);
}

void BM_DdsLoopbackLatency(benchmark::State& state) {
  const std::string prefix = "bench_" + std::to_string(::getpid());
  const pid_t parent = ::getpid();
  const pid_t child = fork();
  if (child == 0) publishStamps(prefix, parent);
  std::unique_ptr<net::DdsParticipant> p;
  std::unique_ptr<net::DdsChannel> rx;
  const net::NodeClock clock;
  mustSucceed(net::DdsParticipant::create(loopback(prefix), p));
  mustSucceed(
      net::DdsChannel::open(*p, {.name = "stamps", .role = net::DdsRole::kReader}, clock, rx));
  LatencyStats stats;
  std::array<std::uint8_t, 64> frame{};
  link::Delivery d;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (auto _ : state) {
    bool got = false;
    while (!got && std::chrono::steady_clock::now() < give_up) {
      got = rx->poll(clock.now(), frame, d);
      if (!got) std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    if (!got) {
      state.SkipWithError("no frame from the publishing process within 20 s");
      break;
    }
    std::int64_t sent_ns = 0;
    std::memcpy(&sent_ns, frame.data(), sizeof sent_ns);
    const auto arrival = clock.epoch + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                           std::chrono::duration<double>(d.arrival_time_s));
    const std::int64_t arrival_ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(arrival.time_since_epoch()).count();
    stats.add(1e-3 * static_cast<double>(arrival_ns - sent_ns));
  }
  kill(child, SIGTERM);
  waitpid(child, nullptr, 0);
  stats.report(state);
}
BENCHMARK(BM_DdsLoopbackLatency)->Name("dds_loopback_latency")->UseRealTime();

// The replica's two topics over loopback, with a master writing commands.
struct ReplicaDdsLink {
  explicit ReplicaDdsLink(const std::string& prefix) {
    mustSucceed(net::DdsParticipant::create(loopback(prefix), master_p));
    mustSucceed(net::DdsParticipant::create(loopback(prefix), replica_p));
    mustSucceed(net::DdsChannel::open(
        *master_p, {.name = "command", .role = net::DdsRole::kWriter, .deadline_s = 0.1}, clock,
        cmd_tx));
    mustSucceed(net::DdsChannel::open(
        *replica_p, {.name = "command", .role = net::DdsRole::kReader, .deadline_s = 0.1}, clock,
        cmd_rx));
    mustSucceed(net::DdsChannel::open(
        *replica_p, {.name = "feedback", .role = net::DdsRole::kWriter, .max_rate_hz = 10.0}, clock,
        fb_tx));
    mustSucceed(net::DdsChannel::open(
        *master_p, {.name = "feedback", .role = net::DdsRole::kReader}, clock, fb_rx));
    end = std::make_unique<scenarios::ReplicaLinkEnd>(*cmd_rx, *fb_tx, scenarios::LinkConfig{});
    master_out = std::make_unique<link::Channel<link::Command>>(*cmd_tx);
  }
  net::NodeClock clock;
  std::unique_ptr<net::DdsParticipant> master_p, replica_p;
  std::unique_ptr<net::DdsChannel> cmd_tx, cmd_rx, fb_tx, fb_rx;
  std::unique_ptr<scenarios::ReplicaLinkEnd> end;
  std::unique_ptr<link::Channel<link::Command>> master_out;
};

void BM_ReplicaCycleDds(benchmark::State& state) {
  ReplicaDdsLink dds("bench_cycle_" + std::to_string(::getpid()));
  OneArmReplica replica;
  LatencyStats stats;
  link::Feedback fb{};
  auto next = std::chrono::steady_clock::now();
  for (auto _ : state) {
    (void)dds.master_out->publish(link::Command{}, dds.clock.now());
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
    const double now = dds.clock.now();
    replica.tick([&](auto&& update) {
      stats.add(timeUs([&] {
        bool fresh = false;
        benchmark::DoNotOptimize(dds.end->receive(now, fresh));
        update();
        dds.end->send(fb, now);
      }));
    });
  }
  stats.report(state);
}
BENCHMARK(BM_ReplicaCycleDds)->Name("replica_cycle_dds")->UseRealTime();

void BM_ReplicaLinkDds(benchmark::State& state) {
  ReplicaDdsLink dds("bench_link_" + std::to_string(::getpid()));
  LatencyStats stats;
  link::Feedback fb{};
  auto next = std::chrono::steady_clock::now();
  for (auto _ : state) {
    // The master's command of this millisecond, then the replica's cycle's link work.
    (void)dds.master_out->publish(link::Command{}, dds.clock.now());
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
    const double now = dds.clock.now();
    stats.add(timeUs([&] {
      bool fresh = false;
      benchmark::DoNotOptimize(dds.end->receive(now, fresh));
      dds.end->send(fb, now);
    }));
  }
  stats.report(state);
}
BENCHMARK(BM_ReplicaLinkDds)->Name("replica_link_dds")->UseRealTime();

}  // namespace
}  // namespace fictel::bench
