// The dense convex QP handed to fictel::qp solvers:
//   min ½xᵀHx + gᵀx   s.t.   A x = b,   l ≤ C x ≤ u,   lb ≤ x ≤ ub.
// Infinite bounds (l = −∞, u = +∞, lb = −∞, ub = +∞) switch a side off. The struct owns its
// storage: size it once with resize() outside the control loop, then overwrite the values every
// tick.
#pragma once

#include <Eigen/Core>

namespace fictel::qp {

struct QpProblem {
  Eigen::MatrixXd H;   ///< n×n Hessian; only the lower triangle is read.
  Eigen::VectorXd g;   ///< n linear term.
  Eigen::MatrixXd A;   ///< n_eq×n equality rows.
  Eigen::VectorXd b;   ///< n_eq right-hand side.
  Eigen::MatrixXd C;   ///< n_ineq×n two-sided inequality rows.
  Eigen::VectorXd l;   ///< n_ineq lower sides (finite or −∞).
  Eigen::VectorXd u;   ///< n_ineq upper sides (finite or +∞).
  Eigen::VectorXd lb;  ///< n variable lower bounds (finite or −∞).
  Eigen::VectorXd ub;  ///< n variable upper bounds (finite or +∞).

  QpProblem() = default;
  QpProblem(int n_vars, int n_eq, int n_ineq) { resize(n_vars, n_eq, n_ineq); }

  /// Allocates every field, zeroes H, g, A, b, C and opens every bound (±∞).
  void resize(int n_vars, int n_eq, int n_ineq);

  int numVars() const { return static_cast<int>(g.size()); }
  int numEq() const { return static_cast<int>(b.size()); }
  int numIneq() const { return static_cast<int>(l.size()); }
  /// ½xᵀHx + gᵀx with H read from its lower triangle.
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const;
};

}  // namespace fictel::qp
