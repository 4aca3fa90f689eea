#include <cmath>
#include <stdexcept>
#include <utility>

#include <fictel/math/param_check.h>
#include <fictel/math/se3.h>
#include <fictel/sim/braced_forearm.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {
namespace {

// Position and linear velocity of a site, world frame (cvel is fresh: mj_step1 computed it).
void siteMotion(const mjModel& m, const mjData& d, int site, Vec3& p, Vec3& v) {
  p = Eigen::Map<const Vec3>(d.site_xpos + 3 * site);
  mjtNum res[6];
  mj_objectVelocity(&m, &d, mjOBJ_SITE, site, res, 0);
  v = Eigen::Map<const Vec3>(res + 3);
}

}  // namespace

std::string BracedForearmParams::validate(const std::string& prefix) const {
  if (auto err = params::checkFields(prefix, {{"support", support, false},
                                              {"stiffness", stiffness, true},
                                              {"damping", damping, false},
                                              {"max_force_n", max_force_n, true},
                                              {"brace_stiffness", brace_stiffness, true},
                                              {"brace_damping", brace_damping, false}});
      !err.empty()) {
    return err;
  }
  if (support > 1.0) return params::fieldMessage(prefix, "support", support, "must be <= 1");
  return {};
}

BracedForearm::BracedForearm(ArmPlant& plant, const BracedForearmParams& params,
                             ExerciseMotion exercise, const std::string& prefix)
    : params_(params), exercise_(std::move(exercise)) {
  if (std::string err = params.validate(prefix); !err.empty()) throw SimError(err);
  const mjModel& m = plant.model();
  mjData& d = plant.data();
  body_ = mj_name2id(&m, mjOBJ_BODY, params.body.c_str());
  brace_site_ = mj_name2id(&m, mjOBJ_SITE, params.brace_site.c_str());
  tool_site_ = mj_name2id(&m, mjOBJ_SITE, params.tool_site.c_str());
  if (body_ < 0) throw SimError(prefix + ".body: no body '" + params.body + "'");
  if (brace_site_ < 0 || m.site_bodyid[brace_site_] != body_) {
    throw SimError(prefix + ".brace_site: no site '" + params.brace_site + "' on body '" +
                   params.body + "'");
  }
  if (tool_site_ < 0) {
    throw SimError(prefix + ".tool_site: no site '" + params.tool_site + "'");
  }
  // Three slide joints, the body's parent the world: its qpos is the displacement from body_pos.
  if (m.body_jntnum[body_] != 3 || m.body_parentid[body_] != 0) {
    throw SimError(prefix + ".body: '" + params.body +
                   "' must be a child of the world with three slide joints");
  }
  const int j0 = m.body_jntadr[body_];
  for (int j = j0; j < j0 + 3; ++j) {
    if (m.jnt_type[j] != mjJNT_SLIDE) {
      throw SimError(prefix + ".body: '" + params.body + "' joints must be slides");
    }
  }
  mass_ = m.body_subtreemass[body_];
  // Strap the forearm on: its brace point onto the tool site, at rest.
  mj_forward(&m, &d);
  const Vec3 offset = Eigen::Map<const Vec3>(d.site_xpos + 3 * tool_site_) -
                      Eigen::Map<const Vec3>(d.site_xpos + 3 * brace_site_);
  for (int k = 0; k < 3; ++k) {
    const int j = j0 + k;
    const Vec3 axis = Eigen::Map<const Vec3>(m.jnt_axis + 3 * j);
    d.qpos[m.jnt_qposadr[j]] += axis.dot(offset);  // slide axes along x, y, z: one each
    d.qvel[m.jnt_dofadr[j]] = 0.0;
  }
  mj_forward(&m, &d);
  p_start_ = Eigen::Map<const Vec3>(d.site_xpos + 3 * brace_site_);
  p_forearm_ = p_intended_ = p_start_;
  if ((p_start_ - Eigen::Map<const Vec3>(d.site_xpos + 3 * tool_site_)).norm() > 1e-9) {
    throw SimError(prefix + ".body: '" + params.body +
                   "' slide axes must be the world's x, y and z");
  }
}

void BracedForearm::apply(ArmPlant& plant) {
  const mjModel& m = plant.model();
  const mjData& d = plant.data();
  Vec3 p_t, v_t, v_f;
  siteMotion(m, d, tool_site_, p_t, v_t);
  siteMotion(m, d, brace_site_, p_forearm_, v_f);
  const BracedForearmParams& p = params_;
  brace_force_ = p.brace_stiffness * (p_forearm_ - p_t) + p.brace_damping * (v_f - v_t);
  const ExerciseSample e = exercise_.at(d.time);
  p_intended_ = p_start_ + e.position;
  muscle_force_ = math::clampNorm(
      p.stiffness * (p_intended_ - p_forearm_) + p.damping * (e.velocity - v_f), p.max_force_n);
  const Vec3 weight = mass_ * Eigen::Map<const Vec3>(m.opt.gravity);
  Vec6 on_forearm = Vec6::Zero();
  on_forearm.head<3>() = muscle_force_ - brace_force_ - p.support * weight;
  Vec6 on_tool = Vec6::Zero();
  on_tool.head<3>() = brace_force_;
  plant.setExternalWrench(brace_site_, on_forearm);
  plant.setExternalWrench(tool_site_, on_tool);
}

}  // namespace fictel::sim
