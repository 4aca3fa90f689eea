// A real transport made worse on purpose: every datagram another ByteChannel delivers is passed
// through a SimulatedChannel at its arrival, so it comes out later (delay, jitter), or not at
// all (loss), by the same code and the same parameters as the simulated link. For networks
// without `tc netem`: the two-host runs meet the delays of `fictel run`. The delay counts from
// the arrival (the hosts' clocks are not synchronised), so the network's own delay adds to it.
#pragma once

#include <array>

#include <fictel/link/channel.h>
#include <fictel/link/simulated_channel.h>
#include <fictel/math/status.h>

namespace fictel::link {

class ImpairedChannel final : public ByteChannel {
 public:
  /// `inner` must outlive the channel.
  explicit ImpairedChannel(ByteChannel& inner) : inner_(&inner) {}

  /// The impairment (SimulatedChannel::configure; its rate limit, if any, applies at arrival).
  Status configure(const SimulatedChannelParams& params) { return stage_.configure(params); }

  /// Sends through the inner transport, unimpaired (impairment is applied where it arrives).
  SendResult send(std::span<const std::uint8_t> bytes, double now_s) override {
    return inner_->send(bytes, now_s);
  }
  /// Moves everything the inner transport delivered into the stage, then the next datagram the
  /// stage delivers by now_s.
  bool poll(double now_s, std::span<std::uint8_t> out, Delivery& delivery) override {
    Delivery d;
    while (inner_->poll(now_s, scratch_, d)) {
      (void)stage_.send(std::span<const std::uint8_t>(scratch_.data(), d.size), d.arrival_time_s);
    }
    return stage_.poll(now_s, out, delivery);
  }
  /// The inner transport's counters, with what the stage lost, dropped or delivered.
  const ChannelCounters& counters() const override {
    counters_ = inner_->counters();
    const ChannelCounters& s = stage_.counters();
    counters_.delivered = s.delivered;
    counters_.lost += s.lost;
    counters_.dropped_overflow += s.dropped_overflow;
    counters_.dropped_rate_limit += s.dropped_rate_limit;
    counters_.duplicated += s.duplicated;
    counters_.reordered += s.reordered;
    counters_.corrupted += s.corrupted;
    return counters_;
  }
  std::size_t maxDatagramBytes() const override { return inner_->maxDatagramBytes(); }
  bool peerAlive() const override { return inner_->peerAlive(); }
  bool overdue() const override { return inner_->overdue(); }

  const SimulatedChannel& stage() const { return stage_; }

 private:
  ByteChannel* inner_;
  SimulatedChannel stage_;
  std::array<std::uint8_t, kMaxFrameBytes> scratch_{};
  mutable ChannelCounters counters_{};
};

}  // namespace fictel::link
