#include <algorithm>
#include <cmath>

#include <fictel/qp/kkt_residuals.h>

namespace fictel::qp {
namespace {

// Primal violation, dual sign error and complementarity of one two-sided constraint lo ≤ v ≤ hi
// with dual y (y < 0 acts on lo, y > 0 on hi).
void accumulateSide(double v, double lo, double hi, double y, KktResiduals& res) {
  res.primal_feasibility = std::max({res.primal_feasibility, lo - v, v - hi});
  if (y > 0.0) {
    if (std::isfinite(hi)) {
      res.complementarity = std::max(res.complementarity, y * std::abs(hi - v));
    } else {
      res.dual_feasibility = std::max(res.dual_feasibility, y);
    }
  } else if (y < 0.0) {
    if (std::isfinite(lo)) {
      res.complementarity = std::max(res.complementarity, -y * std::abs(v - lo));
    } else {
      res.dual_feasibility = std::max(res.dual_feasibility, -y);
    }
  }
}

}  // namespace

KktResiduals computeKktResiduals(const QpProblem& p, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 const Eigen::Ref<const Eigen::VectorXd>& y_eq,
                                 const Eigen::Ref<const Eigen::VectorXd>& y_in,
                                 const Eigen::Ref<const Eigen::VectorXd>& y_bd,
                                 Eigen::VectorXd& scratch) {
  const Eigen::Index n = x.size();
  if (scratch.size() != n) scratch.resize(n);
  KktResiduals res;

  // Stationarity with H read from its lower triangle, as the solver does.
  scratch.noalias() = p.H.selfadjointView<Eigen::Lower>() * x;
  scratch += p.g + y_bd;
  scratch.noalias() += p.A.transpose() * y_eq;
  scratch.noalias() += p.C.transpose() * y_in;
  res.stationarity = n > 0 ? scratch.lpNorm<Eigen::Infinity>() : 0.0;

  for (Eigen::Index i = 0; i < p.A.rows(); ++i) {
    res.primal_feasibility = std::max(res.primal_feasibility, std::abs(p.A.row(i).dot(x) - p.b(i)));
  }
  for (Eigen::Index j = 0; j < p.C.rows(); ++j) {
    accumulateSide(p.C.row(j).dot(x), p.l(j), p.u(j), y_in(j), res);
  }
  for (Eigen::Index k = 0; k < n; ++k) accumulateSide(x(k), p.lb(k), p.ub(k), y_bd(k), res);
  res.primal_feasibility = std::max(res.primal_feasibility, 0.0);
  return res;
}

}  // namespace fictel::qp
