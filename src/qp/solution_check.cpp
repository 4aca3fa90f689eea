// The checks behind the solver's claims: the KKT residuals of a point before it is called optimal,
// a Farkas certificate before the problem is called infeasible, and the report's residuals.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fictel/qp/dense_qp_solver.h>
#include <fictel/qp/kkt_residuals.h>

namespace fictel::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// y = Hx with H symmetric and only its lower triangle read: column j adds H(j:n, j)·x_j to y(j:n)
// and H(j+1:n, j)ᵀx(j+1:n) to y_j.
void lowerSymmetricTimes(const Eigen::MatrixXd& h, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const auto n = static_cast<int>(x.size());
  y.setZero();
  for (int j = 0; j < n; ++j) {
    const double* col = &h(0, j);
    const double xj = x(j);
    double dot = 0.0;
    for (int i = j + 1; i < n; ++i) {
      y(i) += col[i] * xj;
      dot += col[i] * x(i);
    }
    y(j) += col[j] * xj + dot;
  }
}

}  // namespace

DenseQpSolver::Check DenseQpSolver::checkOptimality(const QpProblem& p) {
  const double tol = settings_.optimality_tol;
  const double x_norm = x_.lpNorm<Eigen::Infinity>();
  if (!std::isfinite(x_norm)) return Check::active_drift;
  // Active constraints on their sides: the dual loop never re-scans them, so drift of the
  // factorisation would go unseen otherwise.
  const double primal_tol = tol * (1.0 + x_norm);
  checked_active_residual_ = 0.0;
  checked_complementarity_ = 0.0;
  checked_stationarity_ = kInf;
  tmp_.setZero();  // Nᵀy
  for (int j = 0; j < q_; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const int id = act_id_[k];
    const int side = act_side_[k];
    const double y = -side * u_(j);
    double value = 0.0, inv_norm = 1.0;
    switch (kindOf(id)) {
      case Kind::eq:
        value = p.A.row(id).dot(x_);
        tmp_.noalias() += y * p.A.row(id).transpose();
        inv_norm = inv_norm_(id);
        break;
      case Kind::row:
        // C·x from the final scan (x has not moved since): below 128 columns Eigen's gemv sums
        // each row in order, as the row's dot product does, up to the sign of a zero, which
        // |side·value − β| does not see.
        value = n_ < 128 ? cx_(id - n_eq_) : p.C.row(id - n_eq_).dot(x_);
        tmp_.noalias() += y * p.C.row(id - n_eq_).transpose();
        inv_norm = rowInvNorm(p, id);  // a warm-started row may not have it yet
        break;
      case Kind::bound: {
        const int b = id - n_eq_ - n_ineq_;
        value = x_(b);
        tmp_(b) += y;
        break;
      }
    }
    const double residual = std::abs(side * value - sideBound(p, id, side));
    checked_active_residual_ = std::max(checked_active_residual_, residual);
    checked_complementarity_ = std::max(checked_complementarity_, std::abs(y) * residual);
    if (!(residual * inv_norm <= primal_tol)) return Check::active_drift;
  }
  // Stationarity of the original problem (in proximal mode it includes ρ(x_c − x)). Hx from the
  // lower triangle by columns (contiguous).
  lowerSymmetricTimes(p.H, x_, kkt_scratch_);
  // One pass for the scale max(‖Hx‖∞, ‖g‖∞, ‖Nᵀy‖∞), the residual ‖Hx + (g + Nᵀy)‖∞ and the
  // objective; a NaN residual entry (overflow in Hx) makes the residual NaN, so the check fails.
  // Hx is read entry by entry: a vectorised dot product's wide loads of entries just stored one by
  // one wait for the stores to retire (HS21: the check was a seventh of the solve).
  double scale_max = 0.0, residual_max = 0.0, xhx = 0.0, gx = 0.0;
  bool residual_nan = false;
  const double* hx = kkt_scratch_.data();
  const double* gv = p.g.data();
  const double* ny = tmp_.data();
  const double* xv = x_.data();
  for (int i = 0; i < n_; ++i) {
    // (pairwise: std::max of a list goes through the stack, a store-forwarding stall per entry)
    scale_max =
        std::max(std::max(scale_max, std::abs(hx[i])), std::max(std::abs(gv[i]), std::abs(ny[i])));
    const double res = hx[i] + (gv[i] + ny[i]);
    residual_nan |= std::isnan(res);
    residual_max = std::max(residual_max, std::abs(res));
    xhx += xv[i] * hx[i];
    gx += gv[i] * xv[i];
  }
  checked_objective_ = 0.5 * xhx + gx;
  const double scale = 1.0 + scale_max;
  checked_stationarity_ = residual_nan ? std::numeric_limits<double>::quiet_NaN() : residual_max;
  if (!(checked_stationarity_ <= tol * scale)) return Check::stationarity;
  return Check::passed;
}

bool DenseQpSolver::certificateHolds(const QpProblem& p) const {
  // For any feasible x: rᵀx = y_eqᵀAx + Σ y_in_j (Cx)_j + Σ y_bd_k x_k ≤ gap with
  // r = Aᵀy_eq + Cᵀy_in + y_bd and gap = bᵀy_eq + Σ σ(y). So gap < 0 excludes every feasible x
  // with ‖x‖∞ < −gap/‖r‖₁; require that reach to be far beyond the iterate's size.
  constexpr double kReach = 1e6;
  constexpr double kGapRel = 1e-10;  // the gap must stand above the rounding of its own sum
  double gap = 0.0, magnitude = 0.0;
  auto support = [&](double y, double lo, double hi) {
    if (y == 0.0) return true;
    const double side = y > 0.0 ? hi : lo;
    if (!std::isfinite(side)) return false;  // σ = +∞: proves nothing
    gap += y * side;
    magnitude += std::abs(y * side);
    return true;
  };
  for (int i = 0; i < n_eq_; ++i) {
    gap += y_eq_(i) * p.b(i);
    magnitude += std::abs(y_eq_(i) * p.b(i));
  }
  for (int j = 0; j < n_ineq_; ++j) {
    if (!support(y_in_(j), p.l(j), p.u(j))) return false;
  }
  for (int k = 0; k < n_; ++k) {
    if (!support(y_bd_(k), p.lb(k), p.ub(k))) return false;
  }
  if (!(gap < -kGapRel * (1.0 + magnitude))) return false;
  // Residual r, accumulated without allocation (cold path: plain loops).
  double r1 = 0.0;
  for (int c = 0; c < n_; ++c) {
    double r = y_bd_(c);
    for (int i = 0; i < n_eq_; ++i) r += p.A(i, c) * y_eq_(i);
    for (int j = 0; j < n_ineq_; ++j) r += p.C(j, c) * y_in_(j);
    r1 += std::abs(r);
  }
  return r1 * kReach * (1.0 + x_.lpNorm<Eigen::Infinity>()) <= -gap;
}

void DenseQpSolver::fillQuality(const QpProblem& p, SolveReport& report, bool checked) {
  report.objective = checked ? checked_objective_ : p.objective(x_);
  if (!checked || settings_.compute_kkt_residuals) {
    const KktResiduals res = computeKktResiduals(p, x_, y_eq_, y_in_, y_bd_, kkt_scratch_);
    report.stationarity = res.stationarity;
    report.primal_feasibility = res.primal_feasibility;
    report.dual_feasibility = res.dual_feasibility;
    report.complementarity = res.complementarity;
    return;
  }
  // After a passed check the residuals are at hand: stationarity and the active constraints from
  // checkOptimality(), the inactive ones from the final scan's C·x (x has not moved since). Only
  // finite sides are ever made active, so no dual pushes against an infinite one.
  double inactive = n_ineq_ > 0 ? (p.l - cx_).cwiseMax(cx_ - p.u).maxCoeff() : 0.0;
  inactive = std::max(inactive, (p.lb - x_).cwiseMax(x_ - p.ub).maxCoeff());
  report.stationarity = checked_stationarity_;
  report.primal_feasibility = std::max({0.0, inactive, checked_active_residual_});
  report.dual_feasibility = 0.0;
  report.complementarity = checked_complementarity_;
}

}  // namespace fictel::qp
