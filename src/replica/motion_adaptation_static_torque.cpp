#include <fictel/replica/motion_adaptation_static_torque.h>

namespace fictel::replica {

JointMat pointForceTorqueJacobian(const Jacobian& jac_point, const Vec3& force) {
  // τ_k = z_k·((c − p_k) × f). Turning joint j ≤ k turns z_k, p_k and c together, which is the
  // same as turning f the other way: −z_k·((c − p_k) × (z_j × f)) = f·(z_j × v_k). Turning j > k
  // moves c alone, by v_j: z_k·(v_j × f) = f·(z_k × v_j). As triple products (f × z_j)·v_k: one
  // cross product per joint, then a 3-term dot product per entry.
  Eigen::Matrix<double, 3, kArmDof> fz;
  for (int j = 0; j < kArmDof; ++j) fz.col(j) = force.cross(Vec3(jac_point.block<3, 1>(3, j)));
  JointMat d;
  for (int k = 0; k < kArmDof; ++k) {
    const Vec3 v_k = jac_point.block<3, 1>(0, k);
    for (int j = 0; j <= k; ++j) {
      d(k, j) = fz.col(j).dot(v_k);
      d(j, k) = d(k, j);
    }
  }
  return d;
}

void computeStaticTorque(const robot::ArmData& data, int flange_site, const LoadParams* payload,
                         Jacobian& jac_flange, StaticTorque& out) {
  out.tau = data.gravity();
  data.gravityJacobian(out.dtau);
  out.payload.setZero();
  if (payload == nullptr || payload->payload_mass == 0.0) return;
  data.siteJacobian(flange_site, jac_flange);
  const math::Pose flange = data.sitePose(flange_site);
  const Jacobian jc = pointJacobian(jac_flange, flange.q * payload->payload_com_flange);
  const Vec3 hold_force = -payload->payload_mass * payload->gravity_W;
  out.payload = jc.topRows<3>().transpose() * hold_force;
  out.tau += out.payload;
  out.dtau += pointForceTorqueJacobian(jc, hold_force);
}

}  // namespace fictel::replica
