#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/replica/load_compensation.h>

namespace fictel::replica {

std::string LoadParams::validate(const std::string& prefix) const {
  if (std::string err = params::checkDeclared(*this, prefix); !err.empty()) return err;
  if (!gravity_W.allFinite()) return prefix + ".gravity must be finite";
  return {};
}

Jacobian pointJacobian(const Jacobian& jac_site, const Vec3& r_W) {
  // v_point = v_site + ω × r = v_site − [r]× ω.
  Jacobian j = jac_site;
  for (int c = 0; c < kArmDof; ++c) {
    const Vec3 w = jac_site.block<3, 1>(3, c);
    j.block<3, 1>(0, c) += w.cross(r_W);
  }
  return j;
}

JointVec loadCompensationTorque(const LoadParams& params, const robot::ArmData& data,
                                int flange_site, const Jacobian& jac_flange) {
  JointVec tau = JointVec::Zero();
  if (params.payload_mass > 0.0) {
    const math::Pose flange = data.sitePose(flange_site);
    const Vec3 r_W = flange.q * params.payload_com_flange;
    const Jacobian jc = pointJacobian(jac_flange, r_W);
    const Vec3 hold_force = -params.payload_mass * params.gravity_W;  // cancels the weight
    tau = jc.topRows<3>().transpose() * hold_force;
  }
  if (params.include_arm) tau += data.gravity();
  return tau;
}

}  // namespace fictel::replica
