// What the environments that draw themselves share (held_chip.cpp, cut_pad_scene.cpp): a scene's
// mocap body found by name, and MuJoCo's row-major 3 × 3 frames as Eigen sees them.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include <fictel/math/types.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim::detail {

using RowMat3 = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;

/// The mocap index of `body`; throws SimError naming `field` when the scene has no such body or
/// it is not a mocap body.
inline int mocapOf(const mjModel& m, const std::string& body, const std::string& field) {
  const int id = mj_name2id(&m, mjOBJ_BODY, body.c_str());
  if (id < 0) throw SimError(field + ": the scene has no body '" + body + "'");
  if (m.body_mocapid[id] < 0) throw SimError(field + ": body '" + body + "' is not a mocap body");
  return m.body_mocapid[id];
}

}  // namespace fictel::sim::detail
