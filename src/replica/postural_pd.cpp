#include <cmath>

#include <Eigen/Cholesky>

#include <fictel/math/param_check.h>
#include <fictel/replica/postural_pd.h>

namespace fictel::replica {

std::string PosturalParams::validate(const std::string& prefix) const {
  if (std::string err = params::checkDeclared(*this, prefix); !err.empty()) return err;
  if (!std::isfinite(singular_damping) || singular_damping < 0.0) {
    return prefix + ".singular_damping must be finite and >= 0";
  }
  return {};
}

JointVec posturalTorque(const PosturalParams& params, const JointVec& q, const JointVec& qd,
                        const JointVec& q_ref, const Jacobian& jac, const JointMat& mass) {
  const Eigen::LLT<JointMat> mllt(mass);
  const Eigen::Matrix<double, kArmDof, 6> minv_jt = mllt.solve(jac.transpose());
  Mat6 lambda_inv = jac * minv_jt;
  lambda_inv.diagonal().array() += params.singular_damping * lambda_inv.trace() / 6.0;
  const Eigen::LDLT<Mat6> lldt(lambda_inv);
  // The damper acts on the null-space velocity N q̇ = q̇ − J̄ J q̇, so its power −(Nq̇)ᵀD(Nq̇) is
  // never positive (Nᵀ D q̇ alone is not symmetric and can inject energy).
  const JointVec qd_null = qd - minv_jt * lldt.solve(jac * qd);
  const JointVec tau0 =
      params.stiffness.cwiseProduct(q_ref - q) - params.damping.cwiseProduct(qd_null);
  // J̄ᵀ τ0 = (J M⁻¹ Jᵀ)⁻¹ J M⁻¹ τ0
  const Vec6 task_part = lldt.solve(minv_jt.transpose() * tau0);
  return tau0 - jac.transpose() * task_part;
}

}  // namespace fictel::replica
