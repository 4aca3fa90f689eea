#include <algorithm>
#include <stdexcept>

#include <fictel/scenarios/trajectory.h>

namespace fictel::scenarios {

double minJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

double minJerkRate(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
}

MinJerkTrajectory::MinJerkTrajectory(std::vector<Waypoint> waypoints)
    : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) throw std::invalid_argument("trajectory needs at least one waypoint");
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    if (!(waypoints_[i].time > waypoints_[i - 1].time)) {
      throw std::invalid_argument("trajectory waypoint " + std::to_string(i) +
                                  ": times must increase strictly");
    }
  }
}

void MinJerkTrajectory::sample(double t, math::Pose& pose, Vec6& twist) const {
  twist.setZero();
  if (t <= waypoints_.front().time) {
    pose = waypoints_.front().pose;
    return;
  }
  if (t >= waypoints_.back().time) {
    pose = waypoints_.back().pose;
    return;
  }
  std::size_t i = 1;
  while (waypoints_[i].time < t) ++i;
  const Waypoint& a = waypoints_[i - 1];
  const Waypoint& b = waypoints_[i];
  const double duration = b.time - a.time;
  const double tau = (t - a.time) / duration;
  const double s = minJerk(tau);
  const double sd = minJerkRate(tau) / duration;
  const Vec3 dp = b.pose.p - a.pose.p;
  const Vec3 w = math::quatLog(b.pose.q * a.pose.q.conjugate());  // rotation a → b, world
  pose.p = a.pose.p + s * dp;
  pose.q = (math::quatExp(s * w) * a.pose.q).normalized();
  twist.head<3>() = sd * dp;
  twist.tail<3>() = sd * w;
}

}  // namespace fictel::scenarios
