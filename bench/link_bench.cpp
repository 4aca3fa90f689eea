#include <array>

#include <fictel/link/channel.h>
#include <fictel/link/codec.h>
#include <fictel/link/simulated_channel.h>

#include "latency_stats.h"
#include "must_succeed.h"

namespace fictel::bench {
namespace {

link::Command benchCommand() {
  link::Command c;
  c.target_arms = link::kAllArms;
  c.operator_state = link::OperatorState::kEnabled;
  c.k_h = 0.5;
  for (link::ArmCommand& a : c.arms) {
    a.p_W_ee_d = {0.4, -0.1, 0.3};
    a.q_W_ee_d = {0.0, 1.0, 0.0, 0.0};
    a.force.enabled = true;
    a.force.axes = 0x04;
    a.force.h_d_W = {0.0, 0.0, -5.0, 0.0, 0.0, 0.0};
    a.interaction.postural_pd = true;
  }
  return c;
}

void BM_EncodeCommand(benchmark::State& state) {
  link::Command c = benchCommand();
  std::array<std::uint8_t, link::kMaxFrameBytes> buf{};
  LatencyStats stats;
  for (auto _ : state) {
    link::EncodeResult r;
    stats.add(timeUs([&] { r = link::encode(c, buf); }));
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(buf.data());
    ++c.header.sequence;
  }
  stats.report(state);
}
BENCHMARK(BM_EncodeCommand)->Name("link_encode_command");

void BM_DecodeCommand(benchmark::State& state) {
  link::Command c = benchCommand();
  std::array<std::uint8_t, link::kMaxFrameBytes> buf{};
  const std::size_t size = link::encode(c, buf).size;
  link::Command out;
  LatencyStats stats;
  for (auto _ : state) {
    link::CodecStatus s;
    stats.add(timeUs([&] { s = link::decode(std::span(buf.data(), size), out); }));
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(out);
  }
  stats.report(state);
}
BENCHMARK(BM_DecodeCommand)->Name("link_decode_command");

// One 1 kHz tick of the command path: publish (encode + queue) and poll (dequeue + decode)
// through a 20 ms simulated channel with jitter.
void BM_ChannelTick(benchmark::State& state) {
  link::SimulatedChannelParams p;
  p.delay_s = 0.02;
  p.jitter = link::JitterModel::kUniform;
  p.jitter_bound_s = 0.005;
  p.allow_reordering = true;
  link::SimulatedChannel wire;
  mustSucceed(wire.configure(p));
  link::Channel<link::Command> tx(wire);
  link::Channel<link::Command> rx(wire);
  const link::Command c = benchCommand();
  link::Command out;
  double t = 0.0;
  LatencyStats stats;
  for (auto _ : state) {
    bool got = false;
    stats.add(timeUs([&] {
      tx.publish(c, t);
      got = rx.poll(t, out);
    }));
    benchmark::DoNotOptimize(got);
    t += 1e-3;
  }
  stats.report(state);
}
BENCHMARK(BM_ChannelTick)->Name("link_channel_tick_command");

}  // namespace
}  // namespace fictel::bench
