#include <cmath>
#include <limits>

#include <fictel/master/desired_pose_history.h>

namespace fictel::master {
namespace {
constexpr double kTimeSlack_s = 1e-6;
}  // namespace

void DesiredPoseHistory::configure(std::size_t capacity) {
  const std::size_t n = capacity < 1 ? 1 : capacity;
  times_.assign(n, 0.0);
  poses_.assign(n, Poses{});
  head_ = 0;
  size_ = 0;
}

void DesiredPoseHistory::push(double time_s, const Poses& x_d_W) {
  if (times_.empty() || !std::isfinite(time_s)) return;
  if (size_ > 0 && !(time_s > newestTime())) {
    poses_[slot(size_ - 1)] = x_d_W;
    return;
  }
  if (size_ < times_.size()) {
    ++size_;
  } else {
    head_ = (head_ + 1) % times_.size();
  }
  times_[slot(size_ - 1)] = time_s;
  poses_[slot(size_ - 1)] = x_d_W;
}

double DesiredPoseHistory::oldestTime() const {
  return size_ == 0 ? std::numeric_limits<double>::quiet_NaN() : times_[slot(0)];
}

double DesiredPoseHistory::newestTime() const {
  return size_ == 0 ? std::numeric_limits<double>::quiet_NaN() : times_[slot(size_ - 1)];
}

bool DesiredPoseHistory::lookup(double time_s, Poses& x_d_W) const {
  if (size_ == 0 || !std::isfinite(time_s)) return false;
  const double t = time_s + kTimeSlack_s;
  if (t < times_[slot(0)]) return false;
  // Largest k with times[k] ≤ t (times increase with k).
  std::size_t lo = 0, hi = size_ - 1;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo + 1) / 2;
    if (times_[slot(mid)] <= t) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  x_d_W = poses_[slot(lo)];
  return true;
}

}  // namespace fictel::master
