#include <mujoco/mujoco.h>

#include <fictel/sim/cut_pad_scene.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {
namespace {

using RowMat3 = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;

int mocapOf(const mjModel& m, const std::string& body, const std::string& field) {
  if (body.empty()) return -1;
  const int id = mj_name2id(&m, mjOBJ_BODY, body.c_str());
  if (id < 0) throw SimError(field + ": the scene has no body '" + body + "'");
  if (m.body_mocapid[id] < 0) throw SimError(field + ": body '" + body + "' is not a mocap body");
  return m.body_mocapid[id];
}

}  // namespace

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
  ids.palm_mocap = mocapOf(m, s.palm_body, prefix + ".palm_body");
  ids.blade_mocap = mocapOf(m, s.blade_body, prefix + ".blade_body");
  return ids;
}

CutPadScene::CutPadScene(ArmPlant& plant, const CutPadSetup& setup, const std::string& prefix)
    : CutPadScene(plant, setup, resolve(plant, setup, prefix)) {}

CutPadScene::CutPadScene(ArmPlant& plant, const CutPadSetup& s, const Ids& ids)
    : pad_(s.pad, Eigen::Map<const Vec3>(plant.model().opt.gravity)),
      ids_(ids),
      tip_offset_(s.blade_tip_m) {
  const ToolPoint blade = motion(plant, 1, tip_offset_);
  tip_ = blade.position;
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
  draw(plant);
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

}  // namespace fictel::sim
