// Scripted Cartesian targets: minimum-jerk moves between timed waypoints (position and
// orientation), giving the pose and twist a scripted operator would command.
#pragma once

#include <string>
#include <vector>

#include <fictel/math/se3.h>

namespace fictel::scenarios {

struct Waypoint {
  double time = 0.0;  ///< [s] time at which the pose is reached
  math::Pose pose;
};

class MinJerkTrajectory {
 public:
  /// Waypoints with strictly increasing times; before the first and after the last the pose holds.
  /// Throws std::invalid_argument naming the waypoint when times do not increase.
  explicit MinJerkTrajectory(std::vector<Waypoint> waypoints);

  /// Pose and world twist [v; ω] at time t. No allocation.
  void sample(double t, math::Pose& pose, Vec6& twist) const;
  double endTime() const { return waypoints_.back().time; }

 private:
  std::vector<Waypoint> waypoints_;
};

/// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on [0, 1] and its derivative ds/dτ.
double minJerk(double tau);
double minJerkRate(double tau);

}  // namespace fictel::scenarios
