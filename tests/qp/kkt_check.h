// Scaled KKT residuals and Farkas-certificate check written independently of the solver (they do
// not call computeKktResiduals), so the tests cross-check the report.
//
// Scaling (all residuals are ∞-norms divided by a magnitude of the same quantity):
//   stationarity  ‖Hx + g + Aᵀy_eq + Cᵀy_in + y_bd‖ / (1 + max(‖Hx‖, ‖g‖, ‖Aᵀy_eq‖, ‖Cᵀy_in‖,
//   ‖y_bd‖)) primal        max violation / (1 + ‖x‖·max row 1-norm of [A; C; I] + largest finite
//   |b|, |l|, |u|, |lb|, |ub|) dual          wrong-sign dual / (1 + ‖y‖) complementary max
//   |y_j|·slack_j / ((1 + ‖y‖)·primal scale)
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <fictel/qp/qp_problem.h>

namespace fictel::qp::testing {

struct ScaledKkt {
  double stationarity = 0.0, primal = 0.0, dual = 0.0, complementarity = 0.0;
  double worst() const { return std::max({stationarity, primal, dual, complementarity}); }
};

inline double infNorm(const Eigen::VectorXd& v) {
  return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0;
}

/// Largest finite |value| among b, l, u, lb, ub, and the primal scale defined above.
inline double primalScale(const QpProblem& p, const Eigen::VectorXd& x) {
  double row1 = 1.0;  // identity rows of the bounds
  for (Eigen::Index i = 0; i < p.A.rows(); ++i) row1 = std::max(row1, p.A.row(i).lpNorm<1>());
  for (Eigen::Index i = 0; i < p.C.rows(); ++i) row1 = std::max(row1, p.C.row(i).lpNorm<1>());
  double bmax = infNorm(p.b);
  auto finiteMax = [&](const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (std::isfinite(v(i))) bmax = std::max(bmax, std::abs(v(i)));
  };
  finiteMax(p.l);
  finiteMax(p.u);
  finiteMax(p.lb);
  finiteMax(p.ub);
  return 1.0 + infNorm(x) * row1 + bmax;
}

inline ScaledKkt scaledKkt(const QpProblem& p, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& y_eq, const Eigen::VectorXd& y_in,
                           const Eigen::VectorXd& y_bd) {
  ScaledKkt s;
  const Eigen::MatrixXd h = p.H.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd hx = h * x, aty = p.A.transpose() * y_eq, cty = p.C.transpose() * y_in;
  const Eigen::VectorXd grad = hx + p.g + aty + cty + y_bd;
  s.stationarity =
      infNorm(grad) /
      (1.0 + std::max({infNorm(hx), infNorm(p.g), infNorm(aty), infNorm(cty), infNorm(y_bd)}));
  const double pscale = primalScale(p, x);
  const double yscale = 1.0 + std::max({infNorm(y_eq), infNorm(y_in), infNorm(y_bd)});
  double viol = p.A.rows() ? infNorm(p.A * x - p.b) : 0.0;
  double wrong = 0.0, comp = 0.0;
  auto side = [&](double v, double lo, double hi, double y) {
    viol = std::max({viol, lo - v, v - hi});
    if (y > 0.0) {
      if (std::isinf(hi))
        wrong = std::max(wrong, y);
      else
        comp = std::max(comp, y * std::abs(hi - v));
    } else if (y < 0.0) {
      if (std::isinf(lo))
        wrong = std::max(wrong, -y);
      else
        comp = std::max(comp, -y * std::abs(v - lo));
    }
  };
  const Eigen::VectorXd cx = p.C * x;
  for (Eigen::Index j = 0; j < cx.size(); ++j) side(cx(j), p.l(j), p.u(j), y_in(j));
  for (Eigen::Index k = 0; k < x.size(); ++k) side(x(k), p.lb(k), p.ub(k), y_bd(k));
  s.primal = viol / pscale;
  s.dual = wrong / yscale;
  s.complementarity = comp / (yscale * pscale);
  return s;
}

/// Checks a Farkas certificate: r = Aᵀy_eq + Cᵀy_in + y_bd ≈ 0 and the support
/// σ = bᵀy_eq + Σ max(y·l, y·u) + Σ max(y·lb, y·ub) < 0. A feasible x would give 0 = rᵀx − (terms
/// ≤ σ), so x would need ‖x‖∞ ≥ −σ/‖r‖₁: returns that radius (infinite for an exact certificate),
/// the radius of the ball around 0 proven to hold no feasible point; ≤ 0 when σ ≥ 0.
inline double certificateRadius(const QpProblem& p, const Eigen::VectorXd& y_eq,
                                const Eigen::VectorXd& y_in, const Eigen::VectorXd& y_bd) {
  const Eigen::VectorXd r = p.A.transpose() * y_eq + p.C.transpose() * y_in + y_bd;
  double sigma = p.b.dot(y_eq);
  auto support = [](double y, double lo, double hi) {
    if (y > 0.0) return y * hi;  // +∞ when hi is open: no certificate
    if (y < 0.0) return y * lo;
    return 0.0;
  };
  for (Eigen::Index j = 0; j < y_in.size(); ++j) sigma += support(y_in(j), p.l(j), p.u(j));
  for (Eigen::Index k = 0; k < y_bd.size(); ++k) sigma += support(y_bd(k), p.lb(k), p.ub(k));
  if (!(sigma < 0.0)) return 0.0;
  const double r1 = r.lpNorm<1>();
  return r1 > 0.0 ? -sigma / r1 : std::numeric_limits<double>::infinity();
}

}  // namespace fictel::qp::testing
