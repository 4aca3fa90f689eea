#include <mujoco/mujoco.h>

#include <fictel/sim/held_chip.h>
#include <fictel/sim/sim_error.h>

#include "mocap_lookup.h"

namespace fictel::sim {
namespace {

using detail::mocapOf;
using detail::RowMat3;

Vec3 siteCentre(const mjData& d, int site, double offset) {
  const Eigen::Map<const RowMat3> R(d.site_xmat + 9 * site);
  return Eigen::Map<const Vec3>(d.site_xpos + 3 * site) + offset * R.col(2);
}

}  // namespace

TactileDomeParams HeldChip::domeOf(const HeldChipSetup& s, int h) {
  TactileDomeParams p = s.dome;
  p.scale_error = s.scale_error[h];
  return p;
}

HeldChip::Ids HeldChip::resolve(const ArmPlant& plant, const HeldChipSetup& s,
                                const std::string& prefix) {
  if (auto e = s.chip.validate(prefix + ".chip"); !e.empty()) throw SimError(e);
  for (int h = 0; h < 2; ++h) {
    if (auto e = domeOf(s, h).validate(prefix + ".dome"); !e.empty()) throw SimError(e);
  }
  Ids ids;
  const mjModel& m = plant.model();
  for (int h = 0; h < 2; ++h) {
    ids.site[h] = plant.siteId(s.tool_sites[h]);
    if (ids.site[h] < 0) {
      throw SimError(prefix + ".tool_sites: the scene has no site '" + s.tool_sites[h] + "'");
    }
    if (!s.dome_bodies[h].empty()) {
      ids.dome_mocap[h] = mocapOf(m, s.dome_bodies[h], prefix + ".dome_bodies");
    }
  }
  ids.chip_mocap = mocapOf(m, s.chip_body, prefix + ".chip_body");
  return ids;
}

HeldChip::HeldChip(ArmPlant& plant, const HeldChipSetup& setup, const std::string& prefix)
    : HeldChip(plant, setup, resolve(plant, setup, prefix)) {}

HeldChip::HeldChip(ArmPlant& plant, const HeldChipSetup& s, const Ids& ids)
    : chip_(s.chip, s.dome, Eigen::Map<const Vec3>(plant.data().mocap_pos + 3 * ids.chip_mocap),
            {siteCentre(plant.data(), ids.site[0], s.dome.offset_m),
             siteCentre(plant.data(), ids.site[1], s.dome.offset_m)},
            Eigen::Map<const Vec3>(plant.model().opt.gravity)),
      reading_{TactileReading(domeOf(s, 0), s.dome.seed),
               TactileReading(domeOf(s, 1), s.dome.seed + 1)},
      site_(ids.site),
      dome_mocap_(ids.dome_mocap),
      chip_mocap_(ids.chip_mocap),
      offset_(s.dome.offset_m) {
  for (int h = 0; h < 2; ++h) centre_[h] = siteCentre(plant.data(), site_[h], offset_);
  draw(plant);
}

DomeMotion HeldChip::motion(const ArmPlant& plant, int h) const {
  mjtNum vel[6];  // [ω; v] of the site, world frame
  mj_objectVelocity(&plant.model(), &plant.data(), mjOBJ_SITE, site_[h], vel, 0);
  DomeMotion m;
  m.center = siteCentre(plant.data(), site_[h], offset_);
  m.angular_velocity = Eigen::Map<const Vec3>(vel);
  const Vec3 r = m.center - Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * site_[h]);
  m.velocity = Eigen::Map<const Vec3>(vel + 3) + m.angular_velocity.cross(r);
  return m;
}

void HeldChip::apply(ArmPlant& plant) {
  const std::array<DomeMotion, 2> m{motion(plant, 0), motion(plant, 1)};
  chip_.step(m, plant.timestep());
  const double t = plant.data().time;
  for (int h = 0; h < 2; ++h) {
    centre_[h] = m[h].center;
    const DomeContact& c = chip_.contact(h);
    const Vec3 site = Eigen::Map<const Vec3>(plant.data().site_xpos + 3 * site_[h]);
    Vec6 w;
    w.head<3>() = c.force_on_dome;
    w.tail<3>() = c.touching ? (c.point - site).cross(c.force_on_dome) : Vec3::Zero();
    plant.setExternalWrench(site_[h], w);
    reading_[h].update(t, c.touching ? c.depth : 0.0, c.normal, c.shear);
  }
  draw(plant);
}

void HeldChip::draw(ArmPlant& plant) const {
  mjData& d = plant.data();
  Eigen::Map<Vec3>(d.mocap_pos + 3 * chip_mocap_) = chip_.position();
  for (int h = 0; h < 2; ++h) {
    if (dome_mocap_[h] < 0) continue;
    Eigen::Map<Vec3>(d.mocap_pos + 3 * dome_mocap_[h]) = centre_[h];
    mju_mat2Quat(d.mocap_quat + 4 * dome_mocap_[h], d.site_xmat + 9 * site_[h]);
  }
}

}  // namespace fictel::sim
