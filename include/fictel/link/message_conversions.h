// Conversions between the plain arrays of the messages and the Eigen / math types the
// controllers use. Inline and allocation-free: they sit on the 1 kHz path.
#pragma once

#include <fictel/link/messages.h>
#include <fictel/math/se3.h>

namespace fictel::link {

inline Vec3 toVec3(const std::array<double, 3>& a) {
  return Vec3(a[0], a[1], a[2]);
}
inline Vec6 toVec6(const std::array<double, 6>& a) {
  Vec6 v;
  for (int i = 0; i < 6; ++i) v[i] = a[static_cast<std::size_t>(i)];
  return v;
}
/// (w, x, y, z) → Eigen quaternion (Eigen's constructor takes w first too).
inline Quat toQuat(const std::array<double, 4>& a) {
  return Quat(a[0], a[1], a[2], a[3]);
}

inline std::array<double, 3> toArray(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
inline std::array<double, 6> toArray(const Vec6& v) {
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}
inline std::array<double, 4> toArray(const Quat& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

inline math::Pose desiredPose(const ArmCommand& arm) {
  return {toVec3(arm.p_W_ee_d), toQuat(arm.q_W_ee_d)};
}
inline void setDesiredPose(ArmCommand& arm, const math::Pose& pose_W_ee_d) {
  arm.p_W_ee_d = toArray(pose_W_ee_d.p);
  arm.q_W_ee_d = toArray(pose_W_ee_d.q);
}
inline math::Pose measuredPose(const ArmFeedback& arm) {
  return {toVec3(arm.p_W_ee), toQuat(arm.q_W_ee)};
}
inline void setMeasuredPose(ArmFeedback& arm, const math::Pose& pose_W_ee) {
  arm.p_W_ee = toArray(pose_W_ee.p);
  arm.q_W_ee = toArray(pose_W_ee.q);
}

inline bool armSelected(ArmMask mask, int arm) {
  return arm >= 0 && arm < kMaxArms && ((mask >> arm) & 1u) != 0;
}
inline bool axisSelected(AxisMask mask, int axis) {
  return axis >= 0 && axis < 6 && ((mask >> axis) & 1u) != 0;
}

}  // namespace fictel::link
