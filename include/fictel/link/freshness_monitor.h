// Decides which received messages the replica (or the master) may use, and when the stream has
// gone stale. Sequence numbers give the order: a message not newer than the last accepted one
// (a duplicate, or one overtaken on the way) is rejected. Staleness has two clocks:
//   silence — now − arrival time of the last accepted message (receiver clock only), and
//   age     — now − send time of the last accepted message (needs sender and receiver to share a
//             clock: the simulation clock, or PTP-synchronised hosts; off by default).
// offer() and stale() never allocate and never throw.
#pragma once

#include <cstdint>
#include <string>

#include <fictel/link/messages.h>
#include <fictel/math/status.h>

namespace fictel::link {

struct FreshnessParams {
  /// Stale when nothing has been accepted for longer than this [s] (> 0). At 1 kHz commands,
  /// tens of missed ticks; at 10 Hz feedback, a few periods.
  double silence_timeout_s = 0.05;
  /// Stale when the last accepted message was sent longer ago than this [s]; 0 = not checked.
  double max_age_s = 0.0;

  /// Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

enum class FreshnessVerdict : std::uint8_t {
  kAccepted,    ///< newer than everything accepted so far: use it
  kDuplicate,   ///< same sequence number as the last accepted message
  kOutOfOrder,  ///< older sequence number than the last accepted message
  kBadTime,     ///< send or arrival time not finite
};

struct FreshnessCounters {
  std::uint64_t accepted = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t out_of_order = 0;
  std::uint64_t bad_time = 0;
};

class FreshnessMonitor {
 public:
  /// Configured with the default parameters.
  FreshnessMonitor() = default;

  /// Validates every field (naming the bad one), then applies them and resets; on failure the
  /// previous configuration is kept.
  Status configure(const FreshnessParams& params);
  /// Forgets every message (e.g. when the sender restarts its sequence numbers).
  void reset();

  /// Judges a message with `header` that arrived at arrival_time_s [s, receiver clock].
  FreshnessVerdict offer(const MessageHeader& header, double arrival_time_s);

  /// True before the first accepted message and whenever a timeout has passed at now_s.
  bool stale(double now_s) const;

  bool hasAccepted() const { return has_accepted_; }
  std::uint64_t lastSequence() const { return last_sequence_; }
  double lastSendTime() const { return last_send_s_; }        ///< [s, sender clock]
  double lastArrivalTime() const { return last_arrival_s_; }  ///< [s, receiver clock]
  /// Arrival − send time of the last accepted message [s] (the one-way delay with a shared
  /// clock).
  double lastLatency() const { return last_arrival_s_ - last_send_s_; }
  const FreshnessCounters& counters() const { return counters_; }
  const FreshnessParams& params() const { return params_; }

 private:
  FreshnessParams params_;
  FreshnessCounters counters_;
  bool has_accepted_ = false;
  std::uint64_t last_sequence_ = 0;
  double last_send_s_ = 0.0;
  double last_arrival_s_ = 0.0;
};

}  // namespace fictel::link
