#include <cmath>
#include <cstdio>

#include <mujoco/mujoco.h>

#include <fictel/sim/cut_pad_scene.h>
#include <fictel/sim/sim_error.h>

#include "mocap_lookup.h"

namespace fictel::sim {

using detail::mocapOf;
using detail::RowMat3;

CutPadScene::Ids CutPadScene::resolve(const ArmPlant& plant, const CutPadSetup& s,
                                      const std::string& prefix) {
  if (auto e = s.pad.validate(prefix + ".pad"); !e.empty()) throw SimError(e);
  if (!std::isfinite(s.blade_tip_m)) throw SimError(prefix + ".blade_tip_m must be finite");
  Ids ids;
  for (int h = 0; h < 2; ++h) {
    ids.site[h] = plant.siteId(s.tool_sites[h]);
    if (ids.site[h] < 0) {
      throw SimError(prefix + ".tool_sites: the scene has no site '" + s.tool_sites[h] + "'");
    }
  }
  const mjModel& m = plant.model();
  if (s.pad_body.empty()) throw SimError(prefix + ".pad_body must name the pad's mocap body");
  ids.pad_mocap = mocapOf(m, s.pad_body, prefix + ".pad_body");
  // Not drawn when not named.
  if (!s.palm_body.empty()) ids.palm_mocap = mocapOf(m, s.palm_body, prefix + ".palm_body");
  if (!s.blade_body.empty()) ids.blade_mocap = mocapOf(m, s.blade_body, prefix + ".blade_body");
  return ids;
}

CutPadScene::CutPadScene(ArmPlant& plant, const CutPadSetup& setup, const std::string& prefix)
    : CutPadScene(plant, setup, resolve(plant, setup, prefix)) {}

CutPadScene::CutPadScene(ArmPlant& plant, const CutPadSetup& s, const Ids& ids)
    : pad_(s.pad, Eigen::Map<const Vec3>(plant.model().opt.gravity)),
      ids_(ids),
      tip_offset_(s.blade_tip_m),
      mark_ends_(s.max_marks),
      mark_length_(s.mark_length_m) {
  if (!(s.mark_length_m > 0.0)) throw SimError("pad.mark_length_m must be positive");
  const ToolPoint blade = motion(plant, 1, tip_offset_);
  tip_ = blade.position;
  heading_ = Eigen::Map<const RowMat3>(plant.data().site_xmat + 9 * ids_.site[1]).col(0);
  draw(plant);
}

ToolPoint CutPadScene::motion(const ArmPlant& plant, int h, double offset) const {
  const mjData& d = plant.data();
  const int site = ids_.site[h];
  mjtNum vel[6];  // [ω; v] of the site, world frame
  mj_objectVelocity(&plant.model(), &d, mjOBJ_SITE, site, vel, 0);
  const Eigen::Map<const RowMat3> R(d.site_xmat + 9 * site);
  const Vec3 r = offset * R.col(2);
  ToolPoint p;
  p.position = Eigen::Map<const Vec3>(d.site_xpos + 3 * site) + r;
  p.velocity = Eigen::Map<const Vec3>(vel + 3) + Eigen::Map<const Vec3>(vel).cross(r);
  return p;
}

void CutPadScene::apply(ArmPlant& plant) {
  const mjData& d = plant.data();
  const ToolPoint palm = motion(plant, 0, 0.0);
  const ToolPoint blade = motion(plant, 1, tip_offset_);
  const Eigen::Map<const RowMat3> R(d.site_xmat + 9 * ids_.site[1]);
  heading_ = R.col(0);
  tip_ = blade.position;
  pad_.step(blade, heading_, palm, d.time, plant.timestep());
  Vec6 w = Vec6::Zero();
  w.head<3>() = pad_.forceOnPalm();
  plant.setExternalWrench(ids_.site[0], w);
  w.head<3>() = pad_.forceOnBlade();
  w.tail<3>() =
      (tip_ - Eigen::Map<const Vec3>(d.site_xpos + 3 * ids_.site[1])).cross(pad_.forceOnBlade());
  plant.setExternalWrench(ids_.site[1], w);
  placeMarks();
  draw(plant);
}

void CutPadScene::placeMarks() {
  // Walks the record from where it was read last: a mark each mark_length along an incision,
  // and one for the rest when an incision ends.
  const std::vector<Vec2>& pts = pad_.points();
  while (marked_incisions_ < pad_.incisions()) {
    const Incision& cut = pad_.incision(marked_incisions_);
    if (cut.count == 0) return;
    if (!anchored_) {
      marked_point_ = cut.first;
      mark_anchor_ = pts[cut.first];
      anchored_ = true;
    }
    for (; marked_point_ < cut.first + cut.count; ++marked_point_) {
      const Vec2& p = pts[marked_point_];
      if ((p - mark_anchor_).norm() >= mark_length_ && marks_used_ < mark_ends_.size()) {
        mark_ends_[marks_used_++] = {mark_anchor_, p};
        mark_anchor_ = p;
      }
    }
    if (cut.open) return;
    const Vec2& last = pts[cut.first + cut.count - 1];
    if ((last - mark_anchor_).norm() >= 0.25 * mark_length_ && marks_used_ < mark_ends_.size()) {
      mark_ends_[marks_used_++] = {mark_anchor_, last};
    }
    ++marked_incisions_;
    anchored_ = false;
  }
}

void CutPadScene::draw(ArmPlant& plant) const {
  mjData& d = plant.data();
  // The pad's body sits at its top surface centre.
  Eigen::Map<Vec3>(d.mocap_pos + 3 * ids_.pad_mocap) = pad_.center();
  const std::array<std::pair<int, int>, 2> tools{std::pair{ids_.palm_mocap, ids_.site[0]},
                                                 std::pair{ids_.blade_mocap, ids_.site[1]}};
  for (const auto& [mocap, site] : tools) {
    if (mocap < 0) continue;
    Eigen::Map<Vec3>(d.mocap_pos + 3 * mocap) = Eigen::Map<const Vec3>(d.site_xpos + 3 * site);
    mju_mat2Quat(d.mocap_quat + 4 * mocap, d.site_xmat + 9 * site);
  }
}

void CutPadScene::decorate(mjvScene& scene) const {
  // Thin dark boxes on the pad's top, sliding with it.
  const Vec3 c = pad_.center();
  const float rgba[4] = {0.45f, 0.08f, 0.08f, 1.0f};
  for (std::size_t i = 0; i < marks_used_ && scene.ngeom < scene.maxgeom; ++i) {
    const auto& [a, b] = mark_ends_[i];
    const Vec2 mid = 0.5 * (a + b);
    const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
    const mjtNum size[3] = {0.5 * (b - a).norm(), 0.0005, 0.0003};
    const mjtNum pos[3] = {c.x() + mid.x(), c.y() + mid.y(), c.z() + 0.0002};
    const mjtNum mat[9] = {
        std::cos(yaw), -std::sin(yaw), 0.0, std::sin(yaw), std::cos(yaw), 0.0, 0.0, 0.0, 1.0};
    mjvGeom* g = scene.geoms + scene.ngeom++;
    mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, rgba);
    g->category = mjCAT_DECOR;
  }
}

}  // namespace fictel::sim
