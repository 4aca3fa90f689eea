#include <limits>

#include <fictel/qp/qp_problem.h>

namespace fictel::qp {

void QpProblem::resize(int n_vars, int n_eq, int n_ineq) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  H.setZero(n_vars, n_vars);
  g.setZero(n_vars);
  A.setZero(n_eq, n_vars);
  b.setZero(n_eq);
  C.setZero(n_ineq, n_vars);
  l.setConstant(n_ineq, -kInf);
  u.setConstant(n_ineq, kInf);
  lb.setConstant(n_vars, -kInf);
  ub.setConstant(n_vars, kInf);
}

double QpProblem::objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  // xᵀHx from the lower triangle: diagonal once, strictly lower part twice.
  double quad = 0.0;
  const Eigen::Index n = H.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double col = 0.0;
    for (Eigen::Index i = j + 1; i < n; ++i) col += H(i, j) * x(i);
    quad += x(j) * (H(j, j) * x(j) + 2.0 * col);
  }
  return 0.5 * quad + g.dot(x);
}

}  // namespace fictel::qp
