#include <cmath>

#include <fictel/math/se3.h>

namespace fictel::math {

Vec3 quatLog(const Quat& q_in) {
  // Pick the hemisphere with w ≥ 0 so the angle is the short way round (≤ π).
  const Quat q = q_in.w() < 0.0 ? Quat(-q_in.w(), -q_in.x(), -q_in.y(), -q_in.z()) : q_in;
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // small angle: log ≈ 2·vec, exact to O(|v|³)
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

Quat quatExp(const Vec3& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Quat(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
  const Vec3 axis = w / angle;
  return Quat(Eigen::AngleAxisd(angle, axis));
}

Vec6 poseError(const Pose& desired, const Pose& current) {
  Vec6 e;
  e.head<3>() = desired.p - current.p;
  e.tail<3>() = quatLog(desired.q * current.q.conjugate());
  return e;
}

Pose integrateTwist(const Pose& pose, const Vec6& twist, double dt) {
  Pose out;
  out.p = pose.p + twist.head<3>() * dt;
  out.q = (quatExp(twist.tail<3>() * dt) * pose.q).normalized();
  return out;
}

Vec3 clampNorm(const Vec3& v, double max_norm) {
  const double n = v.norm();
  if (n <= max_norm || n == 0.0) return v;
  return v * (max_norm / n);
}

bool isFinite(const Pose& pose) {
  return pose.p.allFinite() && pose.q.coeffs().allFinite();
}

}  // namespace fictel::math
