// How two hands squeeze a compliant object harder: by closing the grasp. The grasp is the right
// hand's pose in the left hand's frame, T_LR, taken when coordination starts; closing it by d
// moves the hands d closer along the line between them (d < 0: apart), each by d/2 with the
// object's frame midway, the hands' orientations kept. The two-arm MA's closure and hand targets
// and the relative Cartesian controller's reference all follow the same closed grasp, so none of
// them fights a squeeze the other asks for.
#pragma once

#include <algorithm>

#include <fictel/math/se3.h>

namespace fictel::replica {

/// T_LR closed by `closing` [m]. A closing beyond the hands' distance stops short of it (1 mm).
inline math::Pose closedGrasp(const math::Pose& grasp_lr, double closing) {
  const double distance = grasp_lr.p.norm();
  if (!(distance > 0.0) || closing == 0.0) return grasp_lr;
  const double d = std::min(closing, distance - 1e-3);
  return {grasp_lr.p * (1.0 - d / distance), grasp_lr.q};
}

/// A point fixed in the world between the hands (the object's frame, its CoM), in the left hand's
/// frame once the grasp has closed: the left hand came half the closing nearer to it.
inline Vec3 closedInLeft(const Vec3& p_in_left, const math::Pose& grasp_lr, double closing) {
  const double distance = grasp_lr.p.norm();
  if (!(distance > 0.0) || closing == 0.0) return p_in_left;
  const double d = std::min(closing, distance - 1e-3);
  return p_in_left - 0.5 * d * grasp_lr.p / distance;
}

}  // namespace fictel::replica
