// The safety envelope a clinician sets per patient and scenario: a box the tool (the control
// site) stays inside and spheres it never enters (an organ, the patient's face, a fixture). The
// motion adaptation keeps its adapted pose in the allowed set as hard rows of its QP, linearised
// at the adapted pose every tick:
//   box, per axis a:      min_a − p_a ≤ J_p,a·Δq ≤ max_a − p_a
//   sphere (c, r):        n·J_p·Δq ≥ r − |p − c|,   n = (p − c)/|p − c|
// A pose already outside (a reset there, or the O(Δq²) excess of the last step) may not go
// further out but is free to come back: each side is relaxed to 0 when it excludes Δq = 0, so the
// QP stays feasible. The IC tracks the adapted pose, so the tool itself may overshoot a boundary
// by its tracking lag — or be pushed across by the patient; the IC then pulls it back.
// Speed: the step the QP returns is shortened (Δq scaled by one factor ≤ 1, its direction kept)
// until the adapted pose's linearised speed, J_p·Δq/dt and J_r·Δq/dt, is within the bounds. The
// feasible set is convex and holds Δq = 0, so the shorter step meets every row the QP's did.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <fictel/math/types.h>

namespace fictel::replica {

struct ForbiddenSphere {
  Vec3 center = Vec3::Zero();  ///< [m] world
  double radius = 0.0;         ///< [m] > 0
};

struct WorkspaceEnvelope {
  static constexpr int kMaxForbidden = 8;  ///< spheres: rows of the MA's QP, sized at configure

  bool box = false;             ///< the box is in force
  Vec3 box_min = Vec3::Zero();  ///< [m] world, < box_max per axis
  Vec3 box_max = Vec3::Zero();
  std::vector<ForbiddenSphere> forbidden;  ///< at most kMaxForbidden
  double max_speed = 0.0;                  ///< [m/s] of the adapted tool (control site); 0: none
  double max_angular_speed = 0.0;          ///< [rad/s] of its orientation; 0: none

  /// Empty when usable; otherwise a message naming "<prefix>.<field>".
  std::string validate(std::string_view prefix) const;
  /// QP rows the envelope adds: 3 for the box, one per sphere.
  int rows() const { return (box ? 3 : 0) + static_cast<int>(forbidden.size()); }
  /// Signed distance [m] from p to the boundary of the allowed set: > 0 inside, < 0 outside.
  double clearance(const Vec3& p) const;
};

}  // namespace fictel::replica
