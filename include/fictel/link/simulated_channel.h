// A deterministic stand-in for the network: one direction of the link with delay (constant,
// sinusoidal or scheduled), bounded jitter, loss, duplication, corruption, optional reordering and
// a rate limit. Same seed → same deliveries, bit for bit. All memory is allocated in configure();
// send() and poll() never allocate.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <fictel/link/channel.h>
#include <fictel/math/status.h>

namespace fictel::link {

enum class JitterModel : std::uint8_t {
  kNone,             ///< no jitter
  kUniform,          ///< uniform on [−jitter_bound_s, +jitter_bound_s]
  kTruncatedNormal,  ///< normal(0, jitter_stddev_s) truncated to [−jitter_bound_s, +jitter_bound_s]
};

/// What happens to a datagram that finds the in-flight queue full.
enum class OverflowPolicy : std::uint8_t {
  kDropOldest,  ///< the datagram sent earliest leaves the queue to make room
  kDropNewest,  ///< the new datagram is dropped (send() returns kDroppedOverflow)
};

/// One point of a delay schedule: from time_s on (sender clock, [s]), the delay is delay_s [s],
/// linearly interpolated to the next point.
struct DelayBreakpoint {
  double time_s = 0.0;
  double delay_s = 0.0;
};
inline constexpr int kMaxDelayBreakpoints = 8;

/// Tolerance of the rate limit on the send clock [s]: a sender ticking at k·Δt in floating point
/// lands a few ulps short of the period; this keeps 10 Hz at 10 Hz (spacing ≥ period − 1 ns).
inline constexpr double kRateLimitTolerance_s = 1e-9;

struct SimulatedChannelParams {
  // One-way delay d(t) of a datagram sent at t:
  //   no schedule:  d(t) = delay_s + delay_sine_amplitude_s · sin(2π·t / delay_sine_period_s)
  //   schedule:     piecewise-linear through delay_schedule[0 .. delay_schedule_size), held
  //                 constant before the first and after the last point.
  double delay_s = 0.0;                 ///< [s] ≥ 0
  double delay_sine_amplitude_s = 0.0;  ///< [s] ≥ 0, ≤ delay_s
  double delay_sine_period_s = 1.0;     ///< [s] > 0
  std::array<DelayBreakpoint, kMaxDelayBreakpoints> delay_schedule{};
  int delay_schedule_size = 0;  ///< 0 = no schedule; times strictly increasing

  JitterModel jitter = JitterModel::kNone;
  double jitter_bound_s = 0.0;  ///< [s] ≥ 0, ≤ the smallest delay (nothing arrives before sent)
  double jitter_stddev_s = 0.0;  ///< [s] > 0 for kTruncatedNormal

  double loss_probability = 0.0;       ///< per datagram, [0, 1]
  double duplicate_probability = 0.0;  ///< per delivered datagram, [0, 1]: one extra copy
  double corrupt_probability = 0.0;    ///< per copy, [0, 1]: one random bit flipped
  /// false: FIFO (a datagram never overtakes one sent before it: it waits behind it);
  /// true: each copy arrives at its own send time + delay + jitter.
  bool allow_reordering = false;
  /// Accept at most one datagram per 1/max_rate_hz of send time [Hz]; 0 = unlimited. The sender
  /// may call send() every tick; the receiver holds the last message (LatestReceiver).
  double max_rate_hz = 0.0;

  // Queue sizing. capacity 0 = automatic: copies × (ceil(T·rate) + 1), with T the longest time
  // a datagram can spend in the queue (max delay + jitter bound + receiver poll period), rate the
  // sender rate (capped by max_rate_hz), copies 2 when duplication is on.
  double sender_rate_hz = 1000.0;         ///< fastest rate the sender calls send() [Hz] > 0
  double receiver_poll_period_s = 0.001;  ///< slowest poll period of the receiver [s] ≥ 0
  std::size_t capacity = 0;               ///< in-flight datagrams; 0 = automatic
  std::size_t max_datagram_bytes = kMaxFrameBytes;  ///< slot size [bytes] > 0
  OverflowPolicy overflow = OverflowPolicy::kDropOldest;

  std::uint64_t seed = 1;

  /// Empty when valid, else a message naming the first bad field and its value.
  std::string validate() const;
  /// Configured delay d(t) (no jitter) of a datagram sent at send_time_s [s].
  double delayAt(double send_time_s) const;
  double minDelay() const;  ///< smallest d(t) over all t [s]
  double maxDelay() const;  ///< largest d(t) over all t [s]
  /// Queue capacity that configure() will allocate.
  std::size_t effectiveCapacity() const;
};

class SimulatedChannel final : public ByteChannel {
 public:
  /// Configured with default parameters (no delay, no loss).
  SimulatedChannel();

  /// Validates every field (naming the bad one), then allocates the queue and resets; on failure
  /// the previous configuration is kept.
  Status configure(const SimulatedChannelParams& params);
  /// Empties the queue, zeroes the counters and re-seeds: the run replays identically.
  void reset();
  /// Changes the impairment online (delay, jitter, loss, ...) without allocating: what is in
  /// flight keeps its arrival time (FIFO: a shorter delay waits behind it), the counters and the
  /// random streams go on. Refused (nothing changed) when invalid, when the new delay needs more
  /// datagrams in flight than the queue holds (configure() for the longest delay), or when the
  /// slot size or the duplication would change.
  Status retune(const SimulatedChannelParams& params);

  SendResult send(std::span<const std::uint8_t> bytes, double now_s) override;
  bool poll(double now_s, std::span<std::uint8_t> out, Delivery& delivery) override;
  const ChannelCounters& counters() const override { return counters_; }
  std::size_t maxDatagramBytes() const override { return params_.max_datagram_bytes; }

  const SimulatedChannelParams& params() const { return params_; }
  std::size_t capacity() const { return capacity_; }
  std::size_t inFlight() const { return count_; }

 private:
  struct Slot {
    double arrival_s = 0.0;
    std::uint64_t send_index = 0;  ///< order of the original send (copies share it)
    std::uint32_t size = 0;
    bool corrupted = false;
  };

  double drawUniform01(std::mt19937_64& rng);
  double drawJitter();
  bool enqueue(std::span<const std::uint8_t> bytes, double arrival_s, std::uint64_t send_index);
  std::size_t ringIndex(std::size_t k) const { return (head_ + k) % capacity_; }
  void removeAt(std::size_t k);

  SimulatedChannelParams params_;
  std::size_t capacity_ = 0;
  std::vector<std::uint8_t> storage_;  ///< capacity × max_datagram_bytes
  std::vector<Slot> slots_;            ///< per storage slot
  std::vector<std::uint32_t> free_;    ///< stack of free slot ids
  std::vector<std::uint32_t> order_;   ///< ring of slot ids sorted by (arrival, send order)
  std::size_t head_ = 0;
  std::size_t count_ = 0;

  // One stream per random decision, so changing one probability leaves the others' draws as
  // they were (a loss sweep keeps the same jitter sequence).
  std::mt19937_64 loss_rng_;
  std::mt19937_64 jitter_rng_;
  std::mt19937_64 duplicate_rng_;
  std::mt19937_64 corrupt_rng_;

  ChannelCounters counters_;
  std::uint64_t next_send_index_ = 0;
  std::uint64_t max_delivered_index_ = 0;
  bool delivered_any_ = false;
  double last_accepted_send_s_ = 0.0;
  bool accepted_any_ = false;
  double last_arrival_s_ = 0.0;  ///< latest arrival queued so far (FIFO mode)
};

}  // namespace fictel::link
