// Sample-and-hold receiving end of a link: drains everything that has arrived, passes it through
// a FreshnessMonitor and keeps the newest accepted message until a newer one comes. The replica
// uses one for commands (1 kHz), the master one for feedback (10 Hz): between feedback messages
// the master keeps rendering the last h_e it received.
#pragma once

#include <cstdint>

#include <fictel/link/channel.h>
#include <fictel/link/freshness_monitor.h>

namespace fictel::link {

template <typename Msg>
class LatestReceiver {
 public:
  /// `channel` must outlive the receiver. The freshness rules are the defaults until configure().
  explicit LatestReceiver(Channel<Msg>& channel) : channel_(&channel) {}

  /// The freshness rules (FreshnessMonitor::configure): forgets the held message on success.
  Status configure(const FreshnessParams& params) {
    Status s = monitor_.configure(params);
    if (s.ok()) held_ = Msg{};
    return s;
  }

  /// Drains every message that has arrived by now_s [s]. Returns how many were accepted (newer
  /// than the held one); when > 0 latest() has changed.
  int update(double now_s) {
    int accepted = 0;
    double arrival_s = 0.0;
    while (channel_->poll(now_s, scratch_, &arrival_s)) {
      if (monitor_.offer(scratch_.header, arrival_s) == FreshnessVerdict::kAccepted) {
        held_ = scratch_;
        ++accepted;
      }
    }
    return accepted;
  }

  bool hasMessage() const { return monitor_.hasAccepted(); }
  /// The held message (a default-constructed one before the first arrival).
  const Msg& latest() const { return held_; }
  bool stale(double now_s) const { return monitor_.stale(now_s); }
  const FreshnessMonitor& monitor() const { return monitor_; }
  /// Forgets the held message and the sequence history (sender restarted).
  void reset() {
    monitor_.reset();
    held_ = Msg{};
  }

 private:
  Channel<Msg>* channel_;
  FreshnessMonitor monitor_;
  Msg held_{};
  Msg scratch_{};
};

}  // namespace fictel::link
