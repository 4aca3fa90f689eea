// KKT residuals of a candidate primal-dual pair of a QpProblem.
//
// Sign convention of the duals (the same as DenseQpSolver's): the Lagrangian stationarity reads
//   H x + g + Aᵀ y_eq + Cᵀ y_in + y_bd = 0,
// y_eq is free, y_in_j ≤ 0 when row j rests on its lower side l_j and ≥ 0 on its upper side u_j,
// and the same for y_bd with lb/ub.
#pragma once

#include <fictel/qp/qp_problem.h>

namespace fictel::qp {

struct KktResiduals {
  double stationarity = 0.0;        ///< ‖Hx + g + Aᵀy_eq + Cᵀy_in + y_bd‖∞
  double primal_feasibility = 0.0;  ///< max(‖Ax − b‖∞, violations of [l, u] and [lb, ub])
  double dual_feasibility = 0.0;    ///< largest |y| pushing against an infinite side
  double complementarity = 0.0;     ///< largest |y_j|·|distance of row j to the side y_j acts on|
};

/// Allocation-free when `scratch` already has n entries (it is resized otherwise).
KktResiduals computeKktResiduals(const QpProblem& problem,
                                 const Eigen::Ref<const Eigen::VectorXd>& x,
                                 const Eigen::Ref<const Eigen::VectorXd>& y_eq,
                                 const Eigen::Ref<const Eigen::VectorXd>& y_in,
                                 const Eigen::Ref<const Eigen::VectorXd>& y_bd,
                                 Eigen::VectorXd& scratch);

}  // namespace fictel::qp
