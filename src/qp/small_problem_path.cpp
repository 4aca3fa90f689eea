// The solver's path for problems of at most six variables solved cold: the Goldfarb–Idnani
// iterations, Givens updates, tolerances and check before `optimal` of the general path
// (dense_qp_solver.cpp, active_set_update.cpp, solution_check.cpp) in one body over stack arrays,
// compiled once per n.
//
// Why a second body: at n ≤ 6 a solve takes 0.1–0.3 µs, and there the general path's fixed costs
// (about 25 calls, Eigen's size checks, the branches for large n, H's envelope) and its chains of
// dependent square roots and divisions were a third of the time (docs/qp.md, sessions 18–21).
// Here every loop over the variables has a known length, H is factored as L̃DL̃ᵀ (no square root
// on the factorisation's chain), J is formed only once a constraint is violated, and the factor
// update of the last constraint added, which nothing reads, is never made.
//
// Anything but a clean solve — a semidefinite or indefinite H, input that fails validation, an
// inconsistent equality, a dependent constraint with nothing to drop, the iteration cap, a failed
// check — returns false having claimed nothing, and the caller solves the problem again on the
// general path, which has the remedies (refinement, proximal iterations, certificates, messages
// naming the field). So this path only ever returns `optimal`, and only after the check.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <fictel/qp/dense_qp_solver.h>
#include <fictel/qp/kkt_residuals.h>

#include "dense_kernels.h"

namespace fictel::qp {
namespace {

constexpr int kMax = detail::kSmallPathMaxVars;

// The step arrays are read only where an earlier step wrote them ([0, q) and the like), which
// GCC's flow analysis cannot follow through the deferred add: its "may be used uninitialized" is a
// false alarm here (valgrind's memcheck of test_qp_small_path reads no uninitialised value).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

// The lambdas below are the steps of one solve; inlined, the compiler sees the whole solve with
// its sizes known (GCC would otherwise call them through their closures).
#if defined(__GNUC__)
#define FICTEL_INLINE __attribute__((always_inline))
#define FICTEL_ASSUME(c)               \
  do {                                 \
    if (!(c)) __builtin_unreachable(); \
  } while (false)
#else
#define FICTEL_INLINE
#define FICTEL_ASSUME(c) ((void)0)
#endif

constexpr double kInf = std::numeric_limits<double>::infinity();

// Jᵀv entry i (column i of J, leading dimension n) as the general path's detail::transposedTimes
// sums it: Eigen's dot for n = 1, the two-lane order otherwise.
FICTEL_INLINE inline double columnDot(const double* J, int n, int i, const double* v) {
  return n == 1 ? J[0] * v[0] : detail::laneDot(J + i * n, v, n);
}

FICTEL_INLINE inline bool sidesValid(const double* lo, const double* hi, int m) {
  bool ok = true;
  for (int i = 0; i < m; ++i) ok &= (lo[i] <= hi[i]) & (lo[i] < kInf) & (hi[i] > -kInf);
  return ok;
}

// Σ a[0:count) in four running sums. Why not one: a chain of dependent additions (a 5 × 5 H's 25)
// is not on the solve's path, but it holds the reorder buffer until it is done, and the Cholesky
// behind it waits (measured: the validation was a tenth of HS268's solve with one sum).
FICTEL_INLINE inline double sumOf(const double* a, int count) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    s0 += a[i];
    s1 += a[i + 1];
    s2 += a[i + 2];
    s3 += a[i + 3];
  }
  for (; i < count; ++i) s0 += a[i];
  return (s0 + s1) + (s2 + s3);
}

}  // namespace

using detail::rotateColumns;

bool DenseQpSolver::solveSmall(const QpProblem& p, Eigen::Ref<Eigen::VectorXd> x,
                               SolveReport& report) {
  static_assert(kMax == 6);
  switch (n_) {
    case 1:
      return solveSmallOf<1>(p, x, report);
    case 2:
      return solveSmallOf<2>(p, x, report);
    case 3:
      return solveSmallOf<3>(p, x, report);
    case 4:
      return solveSmallOf<4>(p, x, report);
    case 5:
      return solveSmallOf<5>(p, x, report);
    case 6:
      return solveSmallOf<6>(p, x, report);
    default:
      return false;
  }
}

template <int N>
bool DenseQpSolver::solveSmallOf(const QpProblem& p, Eigen::Ref<Eigen::VectorXd> x_out,
                                 SolveReport& report) {
  constexpr int n = N;
  const int ne = n_eq_, ni = n_ineq_;
  if (p.H.rows() != n || p.H.cols() != n || p.g.size() != n || p.A.rows() != ne ||
      p.A.cols() != n || p.b.size() != ne || p.C.rows() != ni || p.C.cols() != n ||
      p.l.size() != ni || p.u.size() != ni || p.lb.size() != n || p.ub.size() != n ||
      x_out.size() != n) {
    return false;
  }
  const double* H = p.H.data();
  const double* g = p.g.data();
  const double* A = p.A.data();
  const double* C = p.C.data();
  const double* lo = p.l.data();
  const double* hi = p.u.data();
  const double* lb = p.lb.data();
  const double* ub = p.ub.data();

  // Validation: a finite sum of the entries proves them all finite; anything else goes to the
  // general path, which names the field (or, for a finite sum that overflowed, solves). The rows'
  // norms are computed when a row is first violated (rowInvNormOf()).
  const double probe = (sumOf(H, n * n) + sumOf(g, n)) +
                       (sumOf(A, ne * n) + sumOf(p.b.data(), ne) + sumOf(C, ni * n));
  if (!std::isfinite(probe) || !sidesValid(lo, hi, ni) || !sidesValid(lb, ub, n)) return false;
  double* inv_norm = inv_norm_.data();
  for (int i = 0; i < ne + ni; ++i) inv_norm[i] = -1.0;
  auto rowInvNormOf = [&](int id) FICTEL_INLINE {  // 1/‖row‖ of constraint id (1 for a zero row)
    double& v = inv_norm[id];
    if (v < 0.0) {
      const double* a = id < ne ? A + id : C + (id - ne);
      const int ld = id < ne ? ne : ni;
      double sq = 0.0;
      for (int c = 0; c < n; ++c) sq += a[c * ld] * a[c * ld];
      v = sq > 0.0 ? 1.0 / std::sqrt(sq) : 1.0;
    }
    return v;
  };

  // H = L̃DL̃ᵀ with L̃ unit lower triangular (in L below the diagonal) and D = diag(dk): the general
  // path's factor is L̃D^½. Why not LLᵀ here: each column's square root sat on the chain of
  // dependent operations that every later column waits for; here the chain has one division per
  // column, and the square roots, needed only for J, are independent of each other. A pivot not
  // above the floor (the general path's test: dk is the value whose root it takes) — H
  // semidefinite or worse — is for the general path.
  double L[n * n], J[n * n], R[n * n];
  double dk[n], inv_d[n], d[n], z[n], xv[n], w[n];
  double r[n], u[n], inv_diag[n];
  double max_diag = 0.0;
  for (int i = 0; i < n; ++i) max_diag = std::max(max_diag, std::abs(H[i + i * n]));
  const double floor =
      std::max(detail::kDefinitePivotRel, n * std::numeric_limits<double>::epsilon()) * max_diag;
  if (!(max_diag > 0.0)) return false;
  for (int j = 0; j < n; ++j) {
    double v[n];  // v_k = L̃_jk·dk_k
    double dj = H[j + j * n];
    for (int k = 0; k < j; ++k) {
      v[k] = L[j + k * n] * dk[k];
      dj -= L[j + k * n] * v[k];
    }
    if (!(dj > floor)) return false;
    dk[j] = dj;
    const double inv = 1.0 / dj;
    inv_d[j] = inv;
    for (int i = j + 1; i < n; ++i) {
      double sum = H[i + j * n];
      for (int k = 0; k < j; ++k) sum -= L[i + k * n] * v[k];
      L[i + j * n] = sum * inv;
    }
  }
  // The unconstrained minimum x = −L̃⁻ᵀD⁻¹L̃⁻¹g by two triangular solves. J is formed only when a
  // constraint is first needed (as qpmad does): a problem whose unconstrained minimum is feasible
  // never inverts L̃.
  for (int i = 0; i < n; ++i) {
    double sum = g[i];
    for (int k = 0; k < i; ++k) sum -= L[i + k * n] * w[k];
    w[i] = sum;
  }
  for (int i = 0; i < n; ++i) w[i] *= inv_d[i];
  for (int i = n - 1; i >= 0; --i) {
    double sum = w[i];
    for (int k = i + 1; k < n; ++k) sum -= L[k + i * n] * xv[k];
    xv[i] = sum;
  }
  for (int i = 0; i < n; ++i) xv[i] = -xv[i];
  bool have_j = false;
  // J = L̃⁻ᵀD^−½ (= (L̃D^½)⁻ᵀ, upper triangular): U = L̃⁻ᵀ by columns of dot products, then its
  // columns scaled.
  auto formJ = [&]() FICTEL_INLINE {
    for (int i = 0; i < n; ++i) {
      double* ji = J + i * n;
      for (int rr = 0; rr < i; ++rr) {
        double sum = 0.0;
        for (int j = rr; j < i; ++j) sum += L[i + j * n] * J[rr + j * n];
        ji[rr] = -sum;
      }
      ji[i] = 1.0;
      for (int rr = i + 1; rr < n; ++rr) ji[rr] = 0.0;
    }
    for (int i = 0; i < n; ++i) {
      const double scale = 1.0 / std::sqrt(dk[i]);
      for (int rr = 0; rr <= i; ++rr) J[rr + i * n] *= scale;
    }
    have_j = true;
  };

  int q = 0;
  std::int8_t* active = side_.data();
  for (int i = 0; i < ne + ni + n; ++i) active[i] = 0;
  int* act_id = act_id_.data();
  std::int8_t* act_side = act_side_.data();
  double d_tail_sq = 0.0, d_sq = 0.0;

  // d = Jᵀ·(side·normal of id) (w keeps side·normal for a refresh), its head/tail norms, r = R⁻¹d.
  auto finishStep = [&]() FICTEL_INLINE {
    double head = 0.0, tail = 0.0;
    for (int i = 0; i < q; ++i) head += d[i] * d[i];
    for (int i = q; i < n; ++i) tail += d[i] * d[i];
    d_tail_sq = tail;
    d_sq = head + tail;
    for (int i = 0; i < q; ++i) r[i] = d[i];
    for (int j = q - 1; j >= 0; --j) {
      const double* rj = R + j * n;
      const double v = r[j] * inv_diag[j];
      r[j] = v;
      for (int i = 0; i < j; ++i) r[i] -= v * rj[i];
    }
  };
  auto stepVectors = [&](int id, int side, int first, int last) FICTEL_INLINE {
    const double sgn = side;
    if (id >= ne + ni) {
      const int k = id - ne - ni;
      for (int i = first; i < last; ++i) d[i] = sgn * J[k + i * n];
    } else {
      if (first == 0) {
        const double* a = id < ne ? A + id : C + (id - ne);
        const int ld = id < ne ? ne : ni;
        for (int c = 0; c < n; ++c) w[c] = sgn * a[c * ld];
      }
      for (int i = first; i < last; ++i) d[i] = columnDot(J, n, i, w);
    }
    finishStep();
  };
  auto dependent = [&]() FICTEL_INLINE {
    const double tol = settings_.dependency_tol;
    return !(d_tail_sq > tol * tol * d_sq);
  };
  auto sideBound = [&](int id, int side) FICTEL_INLINE {
    if (id < ne) return side * p.b(id);
    if (id < ne + ni) return side > 0 ? lo[id - ne] : -hi[id - ne];
    const int k = id - ne - ni;
    return side > 0 ? lb[k] : -ub[k];
  };
  // x += t·J[:, q:n)·d[q:n), column by column: the inner loops have a known length (and each
  // entry sums its terms in the general path's order).
  auto primalStep = [&](double t) FICTEL_INLINE {
    for (int i = 0; i < n; ++i) z[i] = 0.0;
    for (int j = q; j < n; ++j) {
      const double* jj = J + j * n;
      const double dj = d[j];
      for (int i = 0; i < n; ++i) z[i] += jj[i] * dj;
    }
    for (int i = 0; i < n; ++i) xv[i] += t * z[i];
    for (int i = 0; i < q; ++i) u[i] -= t * r[i];
  };
  // active_set_update.cpp's addToFactor(): rotate d[q:n) onto d[q], J's columns following. The
  // constraint joins the active set at once, its factor update is deferred to the next step that
  // needs J or R (flushAdd(), with d unchanged until then): a solve's last add, whose update
  // nothing reads, is never made (a chain of square roots and divisions per solve).
  int pending = -1;  // the position whose factor update is deferred
  auto add = [&](int id, int side) FICTEL_INLINE {
    act_id[q] = id;
    act_side[q] = static_cast<std::int8_t>(side);
    active[id] = static_cast<std::int8_t>(side);
    pending = q;
    ++q;
  };
  auto flushAdd = [&]() FICTEL_INLINE {
    if (pending < 0) return;
    const int at_q = pending;
    pending = -1;
    // Added after !dependent() only, which needs a nonzero tail d[q:n): q < n. (Told to the
    // compiler, which cannot see it and warns of out-of-bounds entries at N = 1 otherwise.)
    FICTEL_ASSUME(at_q >= 0 && at_q < n);
    double* tau = z;
    double acc = 0.0;
    for (int i = n - 1; i >= at_q; --i) {
      acc += d[i] * d[i];
      tau[i] = acc;
    }
    for (int i = at_q; i < n; ++i) tau[i] = std::sqrt(tau[i]);
    double b = d[n - 1];
    int at = n - 1;
    if constexpr (n > 1) {  // one variable: nothing to rotate
      for (int i = n - 1; i > at_q; --i) {
        const double di = d[i - 1];
        if (b == 0.0) {
          b = di;
          at = i - 1;
          continue;
        }
        if (di == 0.0) continue;
        const double inv_h = 1.0 / tau[i - 1];
        rotateColumns(J + (i - 1) * n, J + at * n, n, di * inv_h, b * inv_h);
        b = tau[i - 1];
        at = i - 1;
      }
      if (at != at_q) {
        for (int k = 0; k < n; ++k) std::swap(J[k + at_q * n], J[k + at * n]);
      }
    }
    d[at_q] = b;
    inv_diag[at_q] = 1.0 / b;
    double* rq = R + at_q * n;
    for (int i = 0; i <= at_q; ++i) rq[i] = d[i];
  };
  // dropFromFactor(): shift R's later columns left, restore the triangle with Givens rotations.
  auto drop = [&](int pos) FICTEL_INLINE {
    active[act_id[pos]] = 0;
    if constexpr (n > 1) {  // one variable: q ≤ 1, nothing to shift
      for (int j = pos; j < q - 1; ++j) {
        double* dst = R + j * n;
        const double* src = R + (j + 1) * n;
        for (int i = 0; i <= j + 1; ++i) dst[i] = src[i];
        act_id[j] = act_id[j + 1];
        act_side[j] = act_side[j + 1];
        u[j] = u[j + 1];
      }
      for (int j = pos; j < q - 1; ++j) {
        const double a = R[j + j * n];
        const double b = R[j + 1 + j * n];
        if (b == 0.0) {
          inv_diag[j] = 1.0 / a;
          continue;
        }
        const double h = std::sqrt(a * a + b * b);
        const double inv_h = 1.0 / h;
        const double c = a * inv_h;
        const double s = b * inv_h;
        R[j + j * n] = h;
        R[j + 1 + j * n] = 0.0;
        inv_diag[j] = inv_h;
        for (int k = j + 1; k < q - 1; ++k) {
          const double rj = R[j + k * n];
          const double rj1 = R[j + 1 + k * n];
          R[j + k * n] = c * rj + s * rj1;
          R[j + 1 + k * n] = c * rj1 - s * rj;
        }
        rotateColumns(J + j * n, J + (j + 1) * n, n, c, s);
      }
    }
    --q;
  };

  // Equalities first, each with the full step onto it; a dependent one that holds is redundant,
  // one that does not is for the general path (its certificate).
  if (ne > 0) formJ();
  for (int i = 0; i < ne; ++i) {
    const double res = detail::colSum(A, ne, i, n, xv) - p.b(i);
    const int side = res > 0.0 ? -1 : 1;
    flushAdd();
    stepVectors(i, side, 0, n);
    if (dependent()) {
      double x_max = 0.0;
      for (int k = 0; k < n; ++k) x_max = std::max(x_max, std::abs(xv[k]));
      if (std::abs(res) * rowInvNormOf(i) <= settings_.primal_tol * (1.0 + x_max)) continue;
      return false;
    }
    const double t = -(side * res) / d_tail_sq;
    primalStep(t);
    add(i, side);
    u[q - 1] = t;
    ++report.factor_updates;
  }
  const int q_eq = q;

  // The dual iterations (runDualIterations()), selecting as selectViolated() does.
  double* cx = cx_.data();
  bool row_norms = false;  // every row's 1/‖row‖ in inv_norm
  double x_norm = 0.0;     // ‖x‖∞ at the last scan
  double inactive = 0.0;   // the largest violation of an inactive constraint at the last scan
  for (;;) {
    const int bound0 = ne + ni;
    double worst = 0.0, x_max = 0.0, violation = 0.0;
    int best = -1, best_side = 0, best_bound = -1;
    for (int k = 0; k < n; ++k) {
      x_max = std::max(x_max, std::abs(xv[k]));
      const double v = std::max(lb[k] - xv[k], xv[k] - ub[k]);
      const double gated = active[bound0 + k] != 0 ? -kInf : v;
      violation = std::max(violation, gated);
      if (gated > worst) {
        worst = gated;
        best_bound = k;
      }
    }
    const double tol = settings_.primal_tol * (1.0 + x_max);
    if (best_bound >= 0 && worst > tol) {
      best = bound0 + best_bound;
      best_side = lb[best_bound] - xv[best_bound] >= xv[best_bound] - ub[best_bound] ? 1 : -1;
    } else {
      worst = tol;
    }
    if (ni > 0) {
      // Two passes without branches but the comparisons (a branch per row on whether it is
      // violated was mispredicted on random problems: n = 6 took 13 % longer than the general
      // path): the rows' violations, then, only if one is violated, their scaled choice — with
      // the row norms, computed the first time (a problem whose rows all hold never needs them).
      int best_row = -1;
      double* gated_row = row_sq_.data();  // free scratch on this path
      double row_max = 0.0;
      for (int j = 0; j < ni; ++j) {
        cx[j] = detail::colSum(C, ni, j, n, xv);
        const double v = std::max(lo[j] - cx[j], cx[j] - hi[j]);
        const double gated = active[ne + j] != 0 ? -kInf : v;
        gated_row[j] = gated;
        row_max = std::max(row_max, gated);
      }
      violation = std::max(violation, row_max);
      if (row_max > 0.0) {
        if (!row_norms) {
          for (int j = 0; j < ni; ++j) rowInvNormOf(ne + j);
          row_norms = true;
        }
        for (int j = 0; j < ni; ++j) {
          const double scaled = gated_row[j] * inv_norm[ne + j];
          if (scaled > worst) {
            worst = scaled;
            best_row = j;
          }
        }
      }
      if (best_row >= 0) {
        best = ne + best_row;
        best_side = lo[best_row] - cx[best_row] >= cx[best_row] - hi[best_row] ? 1 : -1;
      }
    }
    x_norm = x_max;
    inactive = violation;
    if (best < 0) break;
    const int p_id = best, side = best_side;
    double slack = best < bound0 ? -worst / inv_norm[best] : -worst;
    double u_plus = 0.0;
    int dropped = -1;
    for (;;) {
      if (report.iterations >= max_iter_) return false;
      ++report.iterations;
      if (dropped < 0) {
        if (!have_j) formJ();
        flushAdd();
        stepVectors(p_id, side, 0, n);
      } else {
        stepVectors(p_id, side, dropped, q + 1);
      }
      const bool dep = dependent();
      double r_max = 0.0;
      for (int j = 0; j < q; ++j) r_max = std::max(r_max, std::abs(r[j]));
      const double r_tol = detail::kRatioTestRelTol * r_max;
      double t1 = kInf;
      int block = -1;
      for (int j = q_eq; j < q; ++j) {
        if (r[j] <= r_tol) continue;
        const double ratio = u[j] / r[j];
        if (ratio < t1) {
          t1 = ratio;
          block = j;
        }
      }
      const double t2 = dep ? kInf : -slack / d_tail_sq;
      if (block < 0 && dep) return false;  // infeasible? the general path writes the certificate
      if (dep) {
        for (int j = 0; j < q; ++j) u[j] -= t1 * r[j];
        u_plus += t1;
        u[block] = 0.0;
        drop(block);
        dropped = block;
        ++report.factor_updates;
        continue;
      }
      const double t = std::min(t1, t2);
      primalStep(t);
      u_plus += t;
      slack += t * d_tail_sq;
      ++report.factor_updates;
      if (t2 <= t1) {
        add(p_id, side);
        u[q - 1] = u_plus;
        break;
      }
      u[block] = 0.0;
      drop(block);
      dropped = block;
    }
  }

  // The duals (writeDuals()) and the check before `optimal` (checkOptimality()) on them.
  double* y_eq = y_eq_.data();
  double* y_in = y_in_.data();
  double* y_bd = y_bd_.data();
  for (int i = 0; i < ne; ++i) y_eq[i] = 0.0;
  for (int i = 0; i < ni; ++i) y_in[i] = 0.0;
  for (int i = 0; i < n; ++i) y_bd[i] = 0.0;
  if (!std::isfinite(x_norm)) return false;
  const double opt_tol = settings_.optimality_tol;
  const double primal_tol = opt_tol * (1.0 + x_norm);
  double active_residual = 0.0, complementarity = 0.0;
  double ny[n] = {};  // Nᵀy
  for (int j = 0; j < q; ++j) {
    const int id = act_id[j];
    const int side = act_side[j];
    const double y = -side * u[j];
    double value = 0.0, inv_n = 1.0;
    if (id < ne + ni) {
      const double* a = id < ne ? A + id : C + (id - ne);
      const int ld = id < ne ? ne : ni;
      if (id < ne) {
        value = detail::colSum(A, ne, id, n, xv);
        y_eq[id] = y;
      } else {
        value = cx[id - ne];  // x has not moved since the final scan
        y_in[id - ne] = y;
      }
      for (int c = 0; c < n; ++c) ny[c] += y * a[c * ld];
      inv_n = rowInvNormOf(id);
    } else {
      const int k = id - ne - ni;
      value = xv[k];
      ny[k] += y;
      y_bd[k] = y;
    }
    const double residual = std::abs(side * value - sideBound(id, side));
    active_residual = std::max(active_residual, residual);
    complementarity = std::max(complementarity, std::abs(y) * residual);
    if (!(residual * inv_n <= primal_tol)) return false;
  }
  double hx[n] = {};  // Hx from the lower triangle by columns
  for (int j = 0; j < n; ++j) {
    const double* col = H + j * n;
    const double xj = xv[j];
    double dot = 0.0;
    for (int i = j + 1; i < n; ++i) {
      hx[i] += col[i] * xj;
      dot += col[i] * xv[i];
    }
    hx[j] += col[j] * xj + dot;
  }
  double scale_max = 0.0, residual_max = 0.0, xhx = 0.0, gx = 0.0;
  bool residual_nan = false;
  for (int i = 0; i < n; ++i) {
    // (pairwise: std::max of a list goes through the stack, a store-forwarding stall per entry)
    scale_max =
        std::max(std::max(scale_max, std::abs(hx[i])), std::max(std::abs(g[i]), std::abs(ny[i])));
    const double res = hx[i] + (g[i] + ny[i]);
    residual_nan |= std::isnan(res);
    residual_max = std::max(residual_max, std::abs(res));
    xhx += xv[i] * hx[i];
    gx += g[i] * xv[i];
  }
  if (residual_nan || !(residual_max <= opt_tol * (1.0 + scale_max))) return false;

  // Optimal: the point, the active set and the report (fillQuality() after a passed check).
  double* x_mem = x_.data();
  double* x_dst = x_out.data();  // a Ref with unit inner stride
  for (int i = 0; i < n; ++i) {
    x_mem[i] = xv[i];
    x_dst[i] = xv[i];
  }
  q_ = q;
  q_eq_ = q_eq;
  rho_ = 0.0;
  report.status = SolveStatus::optimal;
  report.small_problem_path = true;
  report.active_set_size = q;
  report.objective = 0.5 * xhx + gx;
  if (settings_.compute_kkt_residuals) {
    const KktResiduals res = computeKktResiduals(p, x_, y_eq_, y_in_, y_bd_, kkt_scratch_);
    report.stationarity = res.stationarity;
    report.primal_feasibility = res.primal_feasibility;
    report.dual_feasibility = res.dual_feasibility;
    report.complementarity = res.complementarity;
    return true;
  }
  report.stationarity = residual_max;
  report.primal_feasibility = std::max(inactive, active_residual);
  report.dual_feasibility = 0.0;
  report.complementarity = complementarity;
  return true;
}

}  // namespace fictel::qp

#undef FICTEL_INLINE
#undef FICTEL_ASSUME
