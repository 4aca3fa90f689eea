// The Goldfarb–Idnani dual active-set iterations (Math. Programming 27, 1983, Sect. 3):
// start at the unconstrained minimum, add the most violated constraint p with a step that keeps
// every multiplier ≥ 0, drop a blocking constraint when a multiplier would turn negative, stop
// when nothing is violated. Infeasibility shows up as a violated constraint whose normal lies in
// the span of the active ones with no multiplier left to give way (a Farkas certificate).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <fictel/qp/dense_qp_solver.h>

#include "dense_kernels.h"

namespace fictel::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool nonNegativeFinite(double v) {
  return std::isfinite(v) && v >= 0.0;
}

// True when no entry of the plain (contiguous) matrix or vector m is NaN or ±∞. A NaN or ±∞
// entry makes the entries' sum NaN or ±∞, so a finite sum proves them all finite; a sum that
// overflowed from finite entries is told apart by the exact test (cold path). Eight running sums
// so that the loop runs as four independent packet chains (timed alone on a 49 × 14 matrix: 52 ns,
// Eigen's vectorised sum of x·0 103 ns; its allFinite() is slower still).
template <typename Dense>
bool allFinite(const Dense& m) {
  constexpr int kSums = 8;
  const double* a = m.data();
  const auto n = static_cast<std::ptrdiff_t>(m.size());
  double sums[kSums] = {};
  std::ptrdiff_t i = 0;
  for (; i + kSums <= n; i += kSums) {
    for (int k = 0; k < kSums; ++k) sums[k] += a[i + k];
  }
  double total = 0.0;
  for (; i < n; ++i) total += a[i];
  for (int k = 0; k < kSums; ++k) total += sums[k];
  if (std::isfinite(total)) return true;
  for (i = 0; i < n; ++i) {
    if (!std::isfinite(a[i])) return false;
  }
  return true;
}

// Squared norms of the rows of m (column-major: column by column, so the loop is contiguous; each
// row's sum runs over the columns in order, as Eigen's row(i).squaredNorm() does, so the bits
// match) and, in the same pass, whether every entry is finite: a NaN or ±∞ entry makes its row's
// sum NaN or +∞. A finite row whose sum overflows is told apart by the exact check (cold path).
bool rowSquaredNormsFinite(const Eigen::MatrixXd& m, double* sq) {
  const auto rows = static_cast<int>(m.rows());
  const auto cols = static_cast<int>(m.cols());
  if (rows == 0) return true;
  const double* c = m.data();
  for (int i = 0; i < rows; ++i) sq[i] = c[i] * c[i];
  for (int j = 1; j < cols; ++j) {
    c += rows;
    for (int i = 0; i < rows; ++i) sq[i] += c[i] * c[i];
  }
  double any = 0.0;
  for (int i = 0; i < rows; ++i) any += sq[i] * 0.0;
  return !std::isnan(any) || allFinite(m);
}

// True when lo ≤ hi, lo < +∞ and hi > −∞ everywhere (NaN fails the first test). Non-short-circuit
// so that the loop has no branches.
bool sidesValid(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  bool ok = true;
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    ok &= (lo(i) <= hi(i)) & (lo(i) < kInf) & (hi(i) > -kInf);
  }
  return ok;
}

// Zeroes n entries: with loops left as loops in this module (CMakeLists.txt), long arrays still go
// to memset, which is faster there.
template <typename T>
void zeroFill(T* a, int n) {
  if (n * static_cast<int>(sizeof(T)) > 256) {
    std::memset(a, 0, static_cast<std::size_t>(n) * sizeof(T));
  } else {
    for (int i = 0; i < n; ++i) a[i] = T{0};
  }
}

// Rows per variable from which a violated bound is chosen before the rows are scanned (see
// selectViolated): measured on the Maros–Meszaros set, the DUALC family (25–60 rows per
// variable) gains 2×, problems with about one row per variable lose 30–50 % in extra iterations.
constexpr int kBoundsFirstRowsPerVariable = 8;

}  // namespace

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::optimal:
      return "optimal";
    case SolveStatus::infeasible:
      return "infeasible";
    case SolveStatus::iteration_limit:
      return "iteration_limit";
    case SolveStatus::non_convex:
      return "non_convex";
    case SolveStatus::invalid_input:
      return "invalid_input";
    case SolveStatus::inaccurate:
      return "inaccurate";
  }
  return "unknown";
}

Status DenseQpSolver::configure(int n_vars, int n_eq, int n_ineq, const Settings& settings) {
  // Every check before anything is applied (docs/contract.md).
  const auto count = [](const char* field, int v, int min) {
    return Status::invalid(std::string("qp.") + field + " (" + std::to_string(v) +
                           ") must be >= " + std::to_string(min));
  };
  if (n_vars < 1) return count("n_vars", n_vars, 1);
  if (n_eq < 0) return count("n_eq", n_eq, 0);
  if (n_ineq < 0) return count("n_ineq", n_ineq, 0);
  if (settings.max_iterations < 0) {
    return count("settings.max_iterations", settings.max_iterations, 0);
  }
  if (settings.max_proximal_iterations < 0) {
    return count("settings.max_proximal_iterations", settings.max_proximal_iterations, 0);
  }
  const struct {
    const char* name;
    double value;
  } tolerances[] = {{"primal_tol", settings.primal_tol},
                    {"dependency_tol", settings.dependency_tol},
                    {"optimality_tol", settings.optimality_tol},
                    {"proximal_rho", settings.proximal_rho}};
  for (const auto& t : tolerances) {
    if (!nonNegativeFinite(t.value)) {
      return Status::invalid(std::string("qp.settings.") + t.name + " (" + std::to_string(t.value) +
                             ") must be finite and >= 0");
    }
  }
  settings_ = settings;
  n_ = n_vars;
  n_eq_ = n_eq;
  n_ineq_ = n_ineq;
  max_iter_ =
      settings.max_iterations > 0 ? settings.max_iterations : 10 * (2 * n_vars + n_eq + n_ineq);
  max_prox_ =
      settings.max_proximal_iterations > 0 ? settings.max_proximal_iterations : 200 + 10 * n_vars;
  bounds_first_ = n_ineq >= kBoundsFirstRowsPerVariable * n_vars;
  const int m = n_eq + n_ineq + n_vars;
  J_.setZero(n_, n_);
  R_.setZero(n_, n_);
  d_.setZero(n_);
  z_.setZero(n_);
  r_.setZero(n_);
  inv_diag_.setZero(n_);
  u_.setZero(n_);
  tmp_.setZero(n_);
  x_.setZero(n_);
  kkt_scratch_.setZero(n_);
  g_.setZero(n_);
  centre_.setZero(n_);
  envelope_first_.assign(static_cast<std::size_t>(n_), 0);
  envelope_end_.assign(static_cast<std::size_t>(n_), n_);
  restart_id_.assign(static_cast<std::size_t>(n_), -1);
  restart_side_.assign(static_cast<std::size_t>(n_), 0);
  cx_.setZero(n_ineq_);
  inv_norm_.setOnes(n_eq_ + n_ineq_);
  row_sq_.setZero(n_eq_ + n_ineq_);
  y_eq_.setZero(n_eq_);
  y_in_.setZero(n_ineq_);
  y_bd_.setZero(n_);
  act_id_.assign(static_cast<std::size_t>(n_), -1);
  act_side_.assign(static_cast<std::size_t>(n_), 0);
  side_.assign(static_cast<std::size_t>(m), 0);
  warm_id_.assign(static_cast<std::size_t>(n_), -1);
  warm_side_.assign(static_cast<std::size_t>(n_), 0);
  warm_count_ = 0;
  q_ = 0;
  configured_ = true;
  return {};
}

bool DenseQpSolver::validate(const QpProblem& p, SolveReport& report) {
  auto fail = [&](const char* what) {
    report.message = what;
    return false;
  };
  if (!configured_) return fail("solver not configured");
  if (p.H.rows() != n_ || p.H.cols() != n_) return fail("H has the wrong size");
  if (p.g.size() != n_) return fail("g has the wrong size");
  if (p.A.rows() != n_eq_ || p.A.cols() != n_ || p.b.size() != n_eq_) {
    return fail("A or b has the wrong size");
  }
  if (p.C.rows() != n_ineq_ || p.C.cols() != n_ || p.l.size() != n_ineq_ || p.u.size() != n_ineq_) {
    return fail("C, l or u has the wrong size");
  }
  if (p.lb.size() != n_ || p.ub.size() != n_) return fail("lb or ub has the wrong size");
  if (!allFinite(p.H)) return fail("H is not finite");
  if (!allFinite(p.g)) return fail("g is not finite");
  // The finiteness checks of A and C also give their squared row norms (computeRowNorms).
  if (!rowSquaredNormsFinite(p.A, row_sq_.data()) || !allFinite(p.b)) {
    return fail("A or b is not finite");
  }
  // Where most rows' norms are never needed (lazy_row_norms_) the column pass would cost more
  // than the plain check (it stores a running sum per row): those are computed when first needed.
  if (lazy_row_norms_ ? !allFinite(p.C) : !rowSquaredNormsFinite(p.C, row_sq_.data() + n_eq_)) {
    return fail("C is not finite");
  }
  if (!sidesValid(p.l, p.u)) {
    for (int j = 0; j < n_ineq_; ++j) {  // name the problem (cold path)
      if (std::isnan(p.l(j)) || std::isnan(p.u(j))) return fail("l or u is NaN");
      if (p.l(j) == kInf || p.u(j) == -kInf) return fail("l = +inf or u = -inf");
    }
    return fail("l > u");
  }
  if (!sidesValid(p.lb, p.ub)) {
    for (int k = 0; k < n_; ++k) {
      if (std::isnan(p.lb(k)) || std::isnan(p.ub(k))) return fail("lb or ub is NaN");
      if (p.lb(k) == kInf || p.ub(k) == -kInf) return fail("lb = +inf or ub = -inf");
    }
    return fail("lb > ub");
  }
  return true;
}

void DenseQpSolver::computeRowNorms() {
  // From the squared norms validate() left in row_sq_: 1/‖row‖, 1 for a zero row (vectorised; the
  // square root and the division are exact IEEE operations, as in the scalar rowInvNorm()).
  auto invNorms = [&](int first, int count) {
    const auto sq = row_sq_.segment(first, count).array();
    inv_norm_.segment(first, count) = (sq > 0.0).select(sq.sqrt().inverse(), 1.0);
  };
  invNorms(0, n_eq_);
  if (lazy_row_norms_) {
    // Computed when first needed (rowInvNorm), from the row itself (validate() did not sum them).
    inv_norm_.tail(n_ineq_).setConstant(-1.0);
    return;
  }
  // All of them, so that the row scan of selectViolated() has no branch but the comparison.
  invNorms(n_eq_, n_ineq_);
}

double DenseQpSolver::rowInvNorm(const QpProblem& p, int id) {
  double& w = inv_norm_(id);
  if (w < 0.0) {
    const double nrm = p.C.row(id - n_eq_).norm();
    w = nrm > 0.0 ? 1.0 / nrm : 1.0;
  }
  return w;
}

int DenseQpSolver::selectViolated(const QpProblem& p, int& side, double& slack) {
  // The most violated constraint along its unit normal; active ones are skipped. With many more
  // rows than variables the product C·x costs more than the rest of an iteration (O(n·m) against
  // O(n²)), so there a violated bound is taken first, without the product, even if a row is worse
  // (more, cheaper iterations); otherwise the choice over all constraints saves iterations.
  // The tolerance scales with ‖x‖∞, found in the same pass as the worst bound: the bound wins
  // only if it is worse than the tolerance (the same choice as scanning from it).
  const int bound0 = n_eq_ + n_ineq_;
  double worst = 0.0;
  int best = -1, best_side = 0;
  const std::int8_t* active = side_.data();
  double tol = 0.0;
  {
    const double* xv = x_.data();
    const double* lo = p.lb.data();
    const double* hi = p.ub.data();
    const std::int8_t* bound_active = active + bound0;
    int best_bound = -1;
    double x_max = 0.0;
    for (int k = 0; k < n_; ++k) {  // no branch but the comparison (active bounds never win)
      x_max = std::max(x_max, std::abs(xv[k]));
      const double v = std::max(lo[k] - xv[k], xv[k] - hi[k]);
      const double gated = bound_active[k] != 0 ? -kInf : v;
      if (gated > worst) {
        worst = gated;
        best_bound = k;
      }
    }
    tol = settings_.primal_tol * (1.0 + x_max);
    if (best_bound >= 0 && worst > tol) {
      best = bound0 + best_bound;
      best_side = lo[best_bound] - xv[best_bound] >= xv[best_bound] - hi[best_bound] ? 1 : -1;
    } else {
      worst = tol;
    }
  }
  if ((best < 0 || !bounds_first_) && n_ineq_ > 0) {
    // Few rows only (many are faster with Eigen's vectorised kernel); one row: Eigen takes a
    // dot product.
    if (n_ <= detail::kSmallProduct && n_ineq_ > 1 && n_ineq_ <= detail::kSmallProduct) {
      for (int j = 0; j < n_ineq_; ++j)
        cx_(j) = detail::colSum(p.C.data(), n_ineq_, j, n_, x_.data());
    } else {
      cx_.noalias() = p.C * x_;
    }
    const double* cx = cx_.data();
    const double* lo = p.l.data();
    const double* hi = p.u.data();
    const std::int8_t* row_active = active + n_eq_;
    int best_row = -1;
    if (!lazy_row_norms_) {
      // Every row's 1/‖row‖ is known (computeRowNorms): scaled violations without branches; a
      // satisfied row (v ≤ 0) or an active one never beats worst ≥ 0.
      const double* w = inv_norm_.data() + n_eq_;
      for (int j = 0; j < n_ineq_; ++j) {
        const double v = std::max(lo[j] - cx[j], cx[j] - hi[j]) * w[j];
        const double scaled = row_active[j] != 0 ? -kInf : v;
        if (scaled > worst) {
          worst = scaled;
          best_row = j;
        }
      }
    } else {
      for (int j = 0; j < n_ineq_; ++j) {
        const double v = std::max(lo[j] - cx[j], cx[j] - hi[j]);
        if (!(v > 0.0) || row_active[j] != 0) continue;  // the common case: satisfied
        const double scaled = v * rowInvNorm(p, n_eq_ + j);
        if (scaled > worst) {
          worst = scaled;
          best_row = j;
        }
      }
    }
    if (best_row >= 0) {
      best = n_eq_ + best_row;
      best_side = lo[best_row] - cx[best_row] >= cx[best_row] - hi[best_row] ? 1 : -1;
    }
  }
  if (best < 0) return -1;
  side = best_side;
  slack = best < bound0 ? -worst / inv_norm_(best) : -worst;  // unnormalised nᵀx − β < 0
  return best;
}

void DenseQpSolver::writeDuals() {
  // Goldfarb–Idnani multipliers u ≥ 0 satisfy Hx + g = Σ u_j·side_j·row_j; our duals y enter as
  // Hx + g + Σ y_j·row_j = 0, hence y_j = −side_j·u_j.
  zeroFill(y_eq_.data(), n_eq_);
  zeroFill(y_in_.data(), n_ineq_);
  zeroFill(y_bd_.data(), n_);
  for (int j = 0; j < q_; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const int id = act_id_[k];
    const double y = -act_side_[k] * u_(j);
    switch (kindOf(id)) {
      case Kind::eq:
        y_eq_(id) = y;
        break;
      case Kind::row:
        y_in_(id - n_eq_) = y;
        break;
      case Kind::bound:
        y_bd_(id - n_eq_ - n_ineq_) = y;
        break;
    }
  }
}

void DenseQpSolver::writeCertificate(int violated_id, int violated_side) {
  // The violated normal n_p = N r with r_j ≤ 0 on every active inequality, and nᵀ_p x < β_p while
  // N_Aᵀx = β_A. Then λ = (1 on p, −r on A) ≥ 0 on inequalities, Σλn = 0 and Σλβ = β_p − n_pᵀx > 0:
  // Farkas' lemma. In the y convention (y = −side·λ) this is the documented certificate.
  // Components of r inside the ratio-test noise band may carry the wrong sign; they are zero.
  for (int j = 0; j < q_; ++j) u_(j) = j < q_eq_ ? -r_(j) : std::max(0.0, -r_(j));
  writeDuals();
  const double y_p = -violated_side * 1.0;
  switch (kindOf(violated_id)) {
    case Kind::eq:
      y_eq_(violated_id) += y_p;
      break;
    case Kind::row:
      y_in_(violated_id - n_eq_) += y_p;
      break;
    case Kind::bound:
      y_bd_(violated_id - n_eq_ - n_ineq_) += y_p;
      break;
  }
  const double scale = std::max({y_eq_.size() ? y_eq_.lpNorm<Eigen::Infinity>() : 0.0,
                                 y_in_.size() ? y_in_.lpNorm<Eigen::Infinity>() : 0.0,
                                 y_bd_.lpNorm<Eigen::Infinity>()});
  if (scale > 0.0) {
    y_eq_ /= scale;
    y_in_ /= scale;
    y_bd_ /= scale;
  }
}

void DenseQpSolver::unconstrainedMinimum() {
  detail::transposedTimes(J_, g_, tmp_);
  if (n_ <= detail::kSmallProduct) {  // −J·tmp as Eigen forms it: 0 + (−1)·sum
    for (int i = 0; i < n_; ++i) x_(i) = 0.0 - detail::colSum(J_.data(), n_, i, n_, tmp_.data());
  } else {
    x_.noalias() = -J_ * tmp_;
  }
}

bool DenseQpSolver::initialiseActiveSet(const QpProblem& p, SolveReport& report, const int* ids,
                                        const std::int8_t* sides, int count) {
  // The equalities' steps start from the unconstrained minimum. A remembered active set alone
  // does not: it is added without moving x and its closed-form point taken, so there the minimum
  // is needed only if none of it is added.
  const bool from_minimum = n_eq_ > 0 || count == 0;
  if (from_minimum) unconstrainedMinimum();

  // Equalities first, each with the full step that puts x on it; a dependent one must already
  // hold, or the equalities contradict each other.
  for (int i = 0; i < n_eq_; ++i) {
    const double res = p.A.row(i).dot(x_) - p.b(i);
    const int side = res > 0.0 ? -1 : 1;
    computeStepVectors(p, i, side);
    const double slack = side * res;  // ≤ 0
    if (stepIsDependent()) {
      const double tol = settings_.primal_tol * (1.0 + x_.lpNorm<Eigen::Infinity>());
      if (std::abs(res) * inv_norm_(i) <= tol) continue;  // redundant equality
      writeCertificate(i, side);
      return false;
    }
    const int q = q_;
    detail::trailingTimes(J_, q, d_, z_);
    const double t = -slack / d_tail_sq_;
    x_ += t * z_;
    u_.head(q) -= t * r_.head(q);
    addToFactor(i, side);
    u_(q) = t;
    q_eq_ = q_;
    ++report.factor_updates;
  }

  // A remembered active set (warm start, refinement): put it in the factorisation without moving
  // x, then take the minimiser on its intersection in closed form.
  bool added = false;
  for (int w = 0; w < count; ++w) {
    const int id = ids[w];
    const int side = sides[w];
    if (q_ == n_) break;
    if (side_[static_cast<std::size_t>(id)] != 0) continue;
    if (!std::isfinite(sideBound(p, id, side))) continue;  // that side was opened since
    computeStepVectors(p, id, side);
    if (addToFactor(id, side)) {
      added = true;
      ++report.factor_updates;
    }
  }
  if (!added) {
    if (!from_minimum) unconstrainedMinimum();  // J as factored: no add rotated it
    return true;
  }
  closedFormPrimalDual(p);
  dropNegativeMultipliers(p, report);
  return true;
}

void DenseQpSolver::dropNegativeMultipliers(const QpProblem& p, SolveReport& report) {
  // The dual method needs a dual-feasible start: drop the most negative inequality multiplier and
  // recompute the closed-form pair until none is left.
  for (;;) {
    int worst = -1;
    double most_negative = 0.0;
    for (int j = q_eq_; j < q_; ++j) {
      if (u_(j) < most_negative) {
        most_negative = u_(j);
        worst = j;
      }
    }
    if (worst < 0) return;
    dropFromFactor(worst);
    ++report.iterations;
    ++report.factor_updates;
    closedFormPrimalDual(p);
  }
}

DenseQpSolver::Refactored DenseQpSolver::refactor(const QpProblem& p, SolveReport& report) {
  int count = 0;
  for (int j = q_eq_; j < q_; ++j) {
    const auto k = static_cast<std::size_t>(j);
    restart_id_[static_cast<std::size_t>(count)] = act_id_[k];
    restart_side_[static_cast<std::size_t>(count)] = act_side_[k];
    ++count;
  }
  q_ = 0;
  q_eq_ = 0;
  zeroFill(side_.data(), static_cast<int>(side_.size()));
  const bool factored = rho_ > 0.0 ? factorShifted(p, rho_) : factorHessian(p);
  if (!factored) return Refactored::factor_failed;
  return initialiseActiveSet(p, report, restart_id_.data(), restart_side_.data(), count)
             ? Refactored::ok
             : Refactored::equalities_inconsistent;
}

DenseQpSolver::Inner DenseQpSolver::runDualIterations(const QpProblem& p, SolveReport& report) {
  for (;;) {
    int side = 0;
    double slack = 0.0;
    const int p_id = selectViolated(p, side, slack);
    if (p_id < 0) return Inner::optimal;
    double u_plus = 0.0;  // multiplier of the entering constraint
    int dropped = -1;     // after a drop: the position that left (J changed from there to q)
    for (;;) {
      if (report.iterations >= max_iter_) {
        writeDuals();
        return Inner::iteration_limit;
      }
      ++report.iterations;
      if (dropped < 0) {
        computeStepVectors(p, p_id, side);
      } else {
        refreshStepVectors(p_id, side, dropped, q_ + 1);
      }
      const int q = q_;
      const bool dependent = stepIsDependent();
      // Dual step length: the first active inequality whose multiplier reaches zero.
      double r_max = 0.0;
      for (int j = 0; j < q; ++j) r_max = std::max(r_max, std::abs(r_(j)));
      const double r_tol = detail::kRatioTestRelTol * r_max;
      double t1 = kInf;
      int block = -1;
      for (int j = q_eq_; j < q; ++j) {
        if (r_(j) <= r_tol) continue;
        const double ratio = u_(j) / r_(j);
        if (ratio < t1) {
          t1 = ratio;
          block = j;
        }
      }
      // Primal step length: reach the violated constraint.
      const double t2 = dependent ? kInf : -slack / d_tail_sq_;
      if (block < 0 && dependent) {
        writeCertificate(p_id, side);
        return Inner::infeasible;
      }
      if (dependent) {  // pure dual step, then let the blocking constraint go
        u_.head(q) -= t1 * r_.head(q);
        u_plus += t1;
        u_(block) = 0.0;
        dropFromFactor(block);
        dropped = block;
        ++report.factor_updates;
        continue;
      }
      const double t = std::min(t1, t2);
      detail::trailingTimes(J_, q, d_, z_);
      x_ += t * z_;
      u_.head(q) -= t * r_.head(q);
      u_plus += t;
      slack += t * d_tail_sq_;
      ++report.factor_updates;
      if (t2 <= t1) {
        addToFactor(p_id, side);
        u_(q) = u_plus;
        break;
      }
      u_(block) = 0.0;
      dropFromFactor(block);
      dropped = block;
    }
  }
}

void DenseQpSolver::storeWarmStart() {
  warm_count_ = 0;
  for (int j = q_eq_; j < q_; ++j) {
    const auto k = static_cast<std::size_t>(j);
    warm_id_[static_cast<std::size_t>(warm_count_)] = act_id_[k];
    warm_side_[static_cast<std::size_t>(warm_count_)] = act_side_[k];
    ++warm_count_;
  }
}

SolveStatus DenseQpSolver::solve(const QpProblem& p, Eigen::Ref<Eigen::VectorXd> x,
                                 SolveReport& report) {
  // A refinement rebuilds the factorisation; the last one allowed switches a definite H to
  // proximal mode, whose better-conditioned inner problems are the remaining remedy.
  constexpr int kMaxRefinements = 2;
  report = SolveReport{};
  auto finish = [&](SolveStatus status) {
    report.status = status;
    report.active_set_size = q_;
    if (x.size() == x_.size()) x = x_;
    return status;
  };
  auto giveUp = [&](SolveStatus status, const char* why) {
    report.message = why;
    fillQuality(p, report, false);
    return finish(status);
  };
  if (settings_.small_problem_path && configured_ && n_ <= detail::kSmallPathMaxVars &&
      !settings_.warm_start && !bounds_first_ && solveSmall(p, x, report)) {
    return SolveStatus::optimal;
  }
  report = SolveReport{};  // nothing of a small-path attempt counts
  const int warm = settings_.warm_start ? warm_count_ : 0;
  // Few rows are violated where most are far from binding (bounds first) or after a warm start
  // (the last tick's active set is taken as it stands): there a row's norm is computed when the
  // row is first violated. From the unconstrained minimum many rows are: there all are computed
  // at once, vectorised, and the scan has no branch. Measured: the two-arm MA's warm-started
  // 49-row QP 2.20 → 2.06 µs with lazy norms, the SEIKO-like cold solves 7.3 → 8.2 µs.
  lazy_row_norms_ = bounds_first_ || warm > 0;
  if (!validate(p, report) || x.size() != n_) {
    if (report.message[0] == '\0') report.message = "x has the wrong size";
    report.status = SolveStatus::invalid_input;
    return SolveStatus::invalid_input;
  }
  q_ = 0;
  q_eq_ = 0;
  zeroFill(side_.data(), static_cast<int>(side_.size()));
  if (!factorHessian(p)) {
    x_.setZero();
    report.message = "H is not positive semidefinite";
    return finish(SolveStatus::non_convex);
  }
  computeRowNorms();
  g_ = p.g;  // proximal mode starts centred at x_c = 0
  if (rho_ > 0.0) centre_.setZero();

  bool consistent = initialiseActiveSet(p, report, warm_id_.data(), warm_side_.data(), warm);
  for (;;) {
    const Inner inner = consistent ? runDualIterations(p, report) : Inner::infeasible;
    consistent = true;
    if (inner == Inner::iteration_limit) {
      return giveUp(SolveStatus::iteration_limit, "max_iterations reached");
    }
    if (inner == Inner::infeasible) {
      if (certificateHolds(p)) return finish(SolveStatus::infeasible);
      if (report.refinements == kMaxRefinements) {
        return giveUp(SolveStatus::inaccurate, "infeasibility certificate failed its check");
      }
    } else {
      writeDuals();
      const Check check = checkOptimality(p);
      if (check == Check::passed) {
        fillQuality(p, report, true);
        if (settings_.warm_start) storeWarmStart();
        return finish(SolveStatus::optimal);
      }
      if (rho_ > 0.0 && check == Check::stationarity) {
        if (report.proximal_iterations == max_prox_) {
          return giveUp(SolveStatus::iteration_limit, "max_proximal_iterations reached");
        }
        // Re-centre: the inner problem's g becomes g − ρ·x, the factorisation and active set stay.
        ++report.proximal_iterations;
        centre_ = x_;
        g_ = p.g - rho_ * centre_;
        closedFormPrimalDual(p);
        dropNegativeMultipliers(p, report);
        continue;
      }
      if (report.refinements == kMaxRefinements) {
        return giveUp(SolveStatus::inaccurate, check == Check::active_drift
                                                   ? "active constraints drifted off their sides"
                                                   : "stationarity residual above optimality_tol");
      }
    }
    ++report.refinements;
    if (report.refinements == kMaxRefinements && rho_ == 0.0 && settings_.proximal_rho > 0.0) {
      centre_ = x_;
      rho_ = settings_.proximal_rho * max_diag_;
      g_ = p.g - rho_ * centre_;
    }
    const Refactored refactored = refactor(p, report);
    if (refactored == Refactored::factor_failed) {
      return giveUp(SolveStatus::inaccurate, "H + rho*I lost definiteness on refactorisation");
    }
    consistent = refactored == Refactored::ok;  // else a certificate for the check above
  }
}

}  // namespace fictel::qp
