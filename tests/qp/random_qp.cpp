#include "random_qp.h"

#include <cmath>
#include <limits>

namespace fictel::qp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

int uniformInt(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
Eigen::VectorXd gaussianVector(std::mt19937& rng, int n) {
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = nd(rng);
  return v;
}
Eigen::MatrixXd gaussianMatrix(std::mt19937& rng, int r, int c) {
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::MatrixXd m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = nd(rng);
  return m;
}

// Sets the sides of row value v = cᵀx_f: a random kind (lower, upper, both, equal, free) and a
// random margin, zero for a fraction of rows so that x_f sits on them.
void randomSides(std::mt19937& rng, double v, double& lo, double& hi) {
  const double m_lo = uniform(rng, 0.0, 1.0) < 0.25 ? 0.0 : uniform(rng, 0.0, 2.0);
  const double m_hi = uniform(rng, 0.0, 1.0) < 0.25 ? 0.0 : uniform(rng, 0.0, 2.0);
  switch (uniformInt(rng, 0, 9)) {
    case 0:
    case 1:
    case 2:
      lo = v - m_lo;
      hi = kInf;
      break;
    case 3:
    case 4:
    case 5:
      lo = -kInf;
      hi = v + m_hi;
      break;
    case 6:
    case 7:
      lo = v - m_lo;
      hi = v + m_hi;
      break;
    case 8:
      lo = hi = v;
      break;
    default:
      lo = -kInf;
      hi = kInf;
      break;
  }
}

GeneratedQp feasibleBase(std::mt19937& rng, int n, int me, int mi) {
  GeneratedQp out;
  QpProblem& p = out.problem;
  p.resize(n, me, mi);
  p.H = randomSpd(rng, n);
  const Eigen::VectorXd xf = gaussianVector(rng, n);
  out.x_feasible = xf;
  p.A = gaussianMatrix(rng, me, n);
  p.b = p.A * xf;
  p.C = gaussianMatrix(rng, mi, n);
  const Eigen::VectorXd cx = p.C * xf;
  for (int j = 0; j < mi; ++j) randomSides(rng, cx(j), p.l(j), p.u(j));
  for (int k = 0; k < n; ++k) {
    if (uniform(rng, 0.0, 1.0) < 0.5) randomSides(rng, xf(k), p.lb(k), p.ub(k));
  }
  // A gradient that pulls the unconstrained minimum well outside the feasible set.
  p.g = gaussianVector(rng, n) * std::pow(10.0, uniform(rng, -1.0, 1.5));
  return out;
}

// Degeneracies injected into a feasible problem; x_f stays feasible for all of them.
void injectDegeneracy(std::mt19937& rng, GeneratedQp& gq) {
  QpProblem& p = gq.problem;
  const Eigen::VectorXd& xf = gq.x_feasible;
  const int n = p.numVars(), me = p.numEq(), mi = p.numIneq();
  gq.what = "degenerate:";
  // Duplicated inequality rows, with the same or looser/tighter sides that x_f still meets.
  if (mi >= 4) {
    const int dups = uniformInt(rng, 1, std::max(1, mi / 4));
    for (int k = 0; k < dups; ++k) {
      const int src = uniformInt(rng, 0, mi / 2 - 1);
      const int dst = uniformInt(rng, mi / 2, mi - 1);
      const double scale = uniformInt(rng, 0, 1) ? 1.0 : uniform(rng, 0.5, 3.0);
      p.C.row(dst) = scale * p.C.row(src);
      const double v = p.C.row(dst).dot(xf);
      if (uniformInt(rng, 0, 1)) {
        p.l(dst) = scale * p.l(src);
        p.u(dst) = scale * p.u(src);
      } else {
        randomSides(rng, v, p.l(dst), p.u(dst));
      }
    }
    gq.what += " dup-rows";
  }
  // Redundant equalities: a combination of two others with the matching right-hand side.
  if (me >= 3) {
    const int i = uniformInt(rng, 0, me - 2);
    const double a = uniform(rng, -2.0, 2.0), c = uniform(rng, -2.0, 2.0);
    p.A.row(me - 1) = a * p.A.row(i) + c * p.A.row(i + 1 == me - 1 ? 0 : i + 1);
    p.b(me - 1) = p.A.row(me - 1).dot(xf);
    gq.what += " redundant-eq";
  }
  // Zero equality row with b = 0.
  if (me >= 2 && uniformInt(rng, 0, 1)) {
    p.A.row(0).setZero();
    p.b(0) = 0.0;
    gq.what += " zero-eq-row";
  }
  // Zero inequality rows with 0 ∈ [l, u] (both sides may be zero).
  if (mi >= 2) {
    const int j = uniformInt(rng, 0, mi - 1);
    p.C.row(j).setZero();
    p.l(j) = uniformInt(rng, 0, 1) ? 0.0 : -1.0;
    p.u(j) = uniformInt(rng, 0, 1) ? 0.0 : kInf;
    gq.what += " zero-row";
  }
  // Bounds equal on both sides (fixed variables).
  const int fixed = uniformInt(rng, 1, std::max(1, n / 5));
  for (int k = 0; k < fixed; ++k) {
    const int v = uniformInt(rng, 0, n - 1);
    p.lb(v) = p.ub(v) = xf(v);
  }
  gq.what += " fixed-vars";
  // Many constraints tight at x_f and a gradient that makes x_f optimal with strictly positive
  // multipliers on a random subset: primal degeneracy when more than n - me rows are tight.
  if (uniformInt(rng, 0, 1)) {
    const Eigen::VectorXd cx = p.C * xf;
    Eigen::VectorXd grad = -(p.H.selfadjointView<Eigen::Lower>() * xf);
    for (int j = 0; j < mi; ++j) {
      if (uniform(rng, 0.0, 1.0) < 0.5) {
        // Tight lower side, maybe also the upper one (max(): cx may differ from the value the
        // sides were built from in the last bit).
        p.l(j) = cx(j);
        p.u(j) = uniformInt(rng, 0, 3) == 0 ? cx(j) : std::max(p.u(j), cx(j));
        if (p.C.row(j).squaredNorm() > 0.0 && uniformInt(rng, 0, 1)) {
          grad += uniform(rng, 0.1, 2.0) * p.C.row(j).transpose();  // y_j < 0: pushes on l_j
        }
      }
    }
    if (me > 0) grad += p.A.transpose() * gaussianVector(rng, me);
    p.g = grad;
    gq.x_optimal = xf;  // stationary with multipliers of the right sign: the unique minimiser
    gq.what += " tight-vertex";
  }
}

void injectInfeasibility(std::mt19937& rng, GeneratedQp& gq) {
  QpProblem& p = gq.problem;
  const int n = p.numVars(), me = p.numEq(), mi = p.numIneq();
  const int kind = uniformInt(rng, 0, 5);
  const double gap = std::pow(10.0, uniform(rng, -3.0, 0.0));
  if (kind == 0 && me >= 3) {
    // a_last = a_0 + a_1 with b_last = b_0 + b_1 + gap: the equalities contradict.
    p.A.row(me - 1) = p.A.row(0) + p.A.row(1);
    p.b(me - 1) = p.b(0) + p.b(1) + gap;
    gq.what = "infeasible: contradictory equalities";
    return;
  }
  if (kind == 1 && mi >= 3) {
    // c₀ᵀx ≥ β₀, c₁ᵀx ≥ β₁, (c₀ + c₁)ᵀx ≤ β₀ + β₁ − gap: the sum of the first two breaks the third.
    p.C.row(2) = p.C.row(0) + p.C.row(1);
    p.l(0) = uniform(rng, -1.0, 1.0);
    p.l(1) = uniform(rng, -1.0, 1.0);
    p.u(0) = p.u(1) = kInf;
    p.l(2) = -kInf;
    p.u(2) = p.l(0) + p.l(1) - gap;
    gq.what = "infeasible: three rows with an empty intersection";
    return;
  }
  if (kind == 2 && mi >= 2) {
    // cᵀx ≥ 1 and (−s·c)ᵀx ≥ −s·(1 − gap): the row is asked to be ≥ 1 and ≤ 1 − gap.
    const double s = uniform(rng, 0.5, 3.0);
    p.C.row(1) = -s * p.C.row(0);
    p.l(0) = 1.0;
    p.u(0) = kInf;
    p.l(1) = -s * (1.0 - gap);
    p.u(1) = kInf;
    gq.what = "infeasible: a row and its scaled negation";
    return;
  }
  if (kind == 3 && mi >= 1) {
    // Σx ≥ n·(1 + gap) with x ≤ 1 componentwise.
    p.C.row(0).setOnes();
    p.l(0) = n * (1.0 + gap);
    p.u(0) = kInf;
    p.ub.setOnes();
    p.lb = p.lb.cwiseMin(p.ub);
    gq.what = "infeasible: row sum above the box";
    return;
  }
  if (kind == 4 && me >= 1 && n >= 2) {
    // x₀ + x₁ = 2 + gap with x₀, x₁ ≤ 1.
    p.A.row(0).setZero();
    p.A(0, 0) = p.A(0, 1) = 1.0;
    p.b(0) = 2.0 + gap;
    p.ub(0) = p.ub(1) = 1.0;
    p.lb(0) = std::min(p.lb(0), 1.0);
    p.lb(1) = std::min(p.lb(1), 1.0);
    gq.what = "infeasible: equality outside the box";
    return;
  }
  if (mi >= 1) {
    // 0ᵀx ≥ gap.
    p.C.row(mi - 1).setZero();
    p.l(mi - 1) = gap;
    p.u(mi - 1) = kInf;
    gq.what = "infeasible: zero row with l > 0";
    return;
  }
  // No rows to play with: lb > ub cannot be used (invalid input); force x₀ ≥ 1 and x₀ ≤ 1 − gap
  // through an equality instead.
  p.lb(0) = -kInf;
  p.ub(0) = 1.0 - gap;
  p.A.row(0).setZero();
  p.A(0, 0) = 1.0;
  p.b(0) = 1.0;
  gq.what = "infeasible: equality beyond a bound";
}

}  // namespace

Eigen::MatrixXd randomSpd(std::mt19937& rng, int n) {
  const Eigen::MatrixXd m = gaussianMatrix(rng, n, n);
  const double alpha = std::pow(10.0, uniform(rng, -3.0, 0.0));
  Eigen::MatrixXd h = m.transpose() * m / n + alpha * Eigen::MatrixXd::Identity(n, n);
  return 0.5 * (h + h.transpose());
}

GeneratedQp randomQp(std::mt19937& rng, Family family, int n_min, int n_max, int max_rows) {
  const int n = uniformInt(rng, n_min, n_max);
  const int me_max = std::min(n - 1, max_rows / 3);
  int me = uniformInt(rng, 0, me_max);
  int mi = uniformInt(rng, 0, max_rows - me);
  if (family == Family::infeasible) {  // every construction needs a few rows
    me = std::max(me, 3);
    mi = std::min(std::max(mi, 3), max_rows - me);
  }
  GeneratedQp gq = feasibleBase(rng, n, me, mi);
  gq.family = family;
  gq.what = "generic";
  if (family == Family::degenerate) injectDegeneracy(rng, gq);
  if (family == Family::infeasible) injectInfeasibility(rng, gq);
  return gq;
}

}  // namespace fictel::qp::testing
