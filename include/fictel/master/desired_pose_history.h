// The desired poses the master sent, by send time, so that a feedback message (which echoes the
// send time of the last command the replica applied) can be compared with the target the replica
// was actually tracking when it measured — not with today's target, which is a round trip ahead.
// Fixed capacity (allocated in configure); push() and lookup() never allocate.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <fictel/link/messages.h>
#include <fictel/math/se3.h>

namespace fictel::master {

class DesiredPoseHistory {
 public:
  using Poses = std::array<math::Pose, link::kMaxArms>;

  /// Keeps the last `capacity` (≥ 1) entries. Allocates; clears.
  void configure(std::size_t capacity);
  void clear() { size_ = 0; }
  /// Appends (time strictly after the newest), or overwrites the newest (time not after it).
  void push(double time_s, const Poses& x_d_W);
  /// The newest entry sent at or before time_s (+1 µs of rounding slack). False when empty, when
  /// time_s is not finite or when the history does not reach back to time_s.
  bool lookup(double time_s, Poses& x_d_W) const;

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return times_.size(); }
  double oldestTime() const;
  double newestTime() const;

 private:
  std::size_t slot(std::size_t k) const { return (head_ + k) % times_.size(); }

  std::vector<double> times_;
  std::vector<Poses> poses_;
  std::size_t head_ = 0;  // slot of the oldest entry
  std::size_t size_ = 0;
};

}  // namespace fictel::master
