// SE(3) helpers: poses as (position, unit quaternion), errors as 6-vectors [linear; angular].
#pragma once

#include <fictel/math/types.h>

namespace fictel::math {

/// A rigid pose of a frame in the world: position [m] and orientation (unit quaternion).
struct Pose {
  Vec3 p = Vec3::Zero();
  Quat q = Quat::Identity();

  static Pose identity() { return {}; }
  Mat3 rotation() const { return q.toRotationMatrix(); }
  Pose operator*(const Pose& rhs) const { return {p + q * rhs.p, (q * rhs.q).normalized()}; }
  Pose inverse() const {
    const Quat qi = q.conjugate();
    return {-(qi * p), qi};
  }
};

/// Rotation vector (axis·angle, angle in [0, π]) of a unit quaternion; the short way round.
Vec3 quatLog(const Quat& q);
/// Unit quaternion of a rotation vector.
Quat quatExp(const Vec3& w);

/// Error that moves `current` onto `desired`, in the world frame: [p_d − p; log(R_d·Rᵀ)].
Vec6 poseError(const Pose& desired, const Pose& current);

/// Integrates a world-frame twist [v; ω] over dt: p += v·dt, R ← exp(ω·dt)·R.
Pose integrateTwist(const Pose& pose, const Vec6& twist, double dt);

/// The cross-product matrix: skew(a)·b = a × b.
inline Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// Scales v down so that its norm does not exceed max_norm (max_norm ≥ 0).
Vec3 clampNorm(const Vec3& v, double max_norm);

/// True when every coefficient is finite (no NaN, no Inf).
template <typename Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}
bool isFinite(const Pose& pose);

}  // namespace fictel::math
