// The J = L⁻ᵀQ, JᵀN = [R; 0] factorisation of the active set: step vectors, Givens updates when a
// constraint enters or leaves, and the closed-form primal-dual point of an active set.
#include <cmath>
#include <utility>

#include <fictel/qp/dense_qp_solver.h>

#include "dense_kernels.h"

namespace fictel::qp {
using detail::rotateColumns;

double DenseQpSolver::sideBound(const QpProblem& p, int id, int side) const {
  switch (kindOf(id)) {
    case Kind::eq:
      return side * p.b(id);
    case Kind::row:
      return side > 0 ? p.l(id - n_eq_) : -p.u(id - n_eq_);
    case Kind::bound:
      break;
  }
  const int k = id - n_eq_ - n_ineq_;
  return side > 0 ? p.lb(k) : -p.ub(k);
}

void DenseQpSolver::computeStepVectors(const QpProblem& p, int id, int side) {
  const double sgn = side;
  switch (kindOf(id)) {
    case Kind::eq:
      tmp_ = sgn * p.A.row(id).transpose();
      detail::transposedTimes(J_, tmp_, d_);
      break;
    case Kind::row:
      tmp_ = sgn * p.C.row(id - n_eq_).transpose();
      detail::transposedTimes(J_, tmp_, d_);
      break;
    case Kind::bound:
      d_ = sgn * J_.row(id - n_eq_ - n_ineq_).transpose();  // Jᵀe_k is row k of J
      break;
  }
  finishStepVectors();
}

void DenseQpSolver::refreshStepVectors(int id, int side, int first, int last) {
  // Only columns [first, last) of J changed since d_ = Jᵀn was computed for this constraint (a
  // drop rotates no other column), and entry i of the product depends on column i alone: the
  // other entries are still exact. The recomputed ones add their terms in the order of Eigen's
  // product in computeStepVectors() (detail::laneDot), so d_ is bit for bit the full product.
  if (kindOf(id) == Kind::bound) {
    const double sgn = side;
    const int k = id - n_eq_ - n_ineq_;
    for (int i = first; i < last; ++i) d_(i) = sgn * J_(k, i);
  } else {  // tmp_ still holds side·row from computeStepVectors()
    for (int i = first; i < last; ++i) d_(i) = detail::laneDot(&J_(0, i), tmp_.data(), n_);
  }
  finishStepVectors();
}

void DenseQpSolver::finishStepVectors() {
  const int q = q_;
  double head = 0.0, tail = 0.0;
  for (int i = 0; i < q; ++i) head += d_(i) * d_(i);
  for (int i = q; i < n_; ++i) tail += d_(i) * d_(i);
  d_tail_sq_ = tail;
  d_sq_ = head + tail;
  solveR(q);
}

void DenseQpSolver::solveR(int q) {
  // Back substitution by columns of R (contiguous in memory).
  for (int i = 0; i < q; ++i) r_(i) = d_(i);
  for (int j = q - 1; j >= 0; --j) {
    const double* rj = &R_(0, j);
    const double v = r_(j) * inv_diag_(j);
    r_(j) = v;
    for (int i = 0; i < j; ++i) r_(i) -= v * rj[i];
  }
}

bool DenseQpSolver::addToFactor(int id, int side) {
  if (stepIsDependent()) return false;
  // Rotate d[q:n) onto d[q] from the bottom up; J's columns follow so that d stays Jᵀn. The
  // rotation at i meets d[i−1] and b, the gathered tail (±d[i] before any rotation, τ_i = ‖d[i:n)‖
  // after one), and produces τ_{i−1}: precomputing the suffix norms τ keeps the square roots out
  // of the dependency chain.
  const int q = q_;
  double* tau = z_.data();  // z_ is free here: the primal step was taken before the add
  double acc = 0.0;
  for (int i = n_ - 1; i >= q; --i) {
    acc += d_(i) * d_(i);
    tau[i] = acc;
  }
  for (int i = q; i < n_; ++i) tau[i] = std::sqrt(tau[i]);
  // An exact zero d[i−1] (a block-diagonal H's other block: J = L⁻ᵀ keeps the blocks apart until
  // a constraint couples them) has nothing to gather: its column stays as it is and the tail
  // stays in column `at`, and a column swap instead of a chain of rotations puts it at q. (Any
  // orthogonal map of J's columns q.. that sends d[q:n) to ‖d[q:n)‖·e_q will do.)
  double b = d_(n_ - 1);
  int at = n_ - 1;  // the column holding b
  for (int i = n_ - 1; i > q; --i) {
    const double di = d_(i - 1);
    if (b == 0.0) {  // nothing gathered yet: d[i−1] becomes the tail as it is
      b = di;
      at = i - 1;
      continue;
    }
    if (di == 0.0) continue;
    const double inv_h = 1.0 / tau[i - 1];
    rotateColumns(&J_(0, i - 1), &J_(0, at), n_, di * inv_h, b * inv_h);
    b = tau[i - 1];
    at = i - 1;
  }
  if (at != q) {
    double* jq = &J_(0, q);
    double* ja = &J_(0, at);
    for (int k = 0; k < n_; ++k) std::swap(jq[k], ja[k]);
  }
  d_(q) = b;
  for (int i = q + 1; i < n_; ++i) d_(i) = 0.0;
  inv_diag_(q) = 1.0 / b;
  double* rq = &R_(0, q);
  for (int i = 0; i <= q; ++i) rq[i] = d_(i);
  act_id_[static_cast<std::size_t>(q)] = id;
  act_side_[static_cast<std::size_t>(q)] = static_cast<std::int8_t>(side);
  side_[static_cast<std::size_t>(id)] = static_cast<std::int8_t>(side);
  ++q_;
  return true;
}

void DenseQpSolver::dropFromFactor(int pos) {
  const int q = q_;
  side_[static_cast<std::size_t>(act_id_[static_cast<std::size_t>(pos)])] = 0;
  // Shift the later columns of R left: R becomes upper Hessenberg from column pos on.
  for (int j = pos; j < q - 1; ++j) {
    double* dst = &R_(0, j);
    const double* src = &R_(0, j + 1);
    for (int i = 0; i <= j + 1; ++i) dst[i] = src[i];
    act_id_[static_cast<std::size_t>(j)] = act_id_[static_cast<std::size_t>(j + 1)];
    act_side_[static_cast<std::size_t>(j)] = act_side_[static_cast<std::size_t>(j + 1)];
    u_(j) = u_(j + 1);
  }
  // Restore the triangle: rotate rows (j, j+1) of R and columns (j, j+1) of J.
  for (int j = pos; j < q - 1; ++j) {
    const double a = R_(j, j);
    const double b = R_(j + 1, j);
    if (b == 0.0) {  // already triangular here, but the diagonal entry is a new one
      inv_diag_(j) = 1.0 / a;
      continue;
    }
    const double h = std::sqrt(a * a + b * b);
    const double inv_h = 1.0 / h;
    const double c = a * inv_h;
    const double s = b * inv_h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    inv_diag_(j) = inv_h;
    for (int k = j + 1; k < q - 1; ++k) {
      const double rj = R_(j, k);
      const double rj1 = R_(j + 1, k);
      R_(j, k) = c * rj + s * rj1;
      R_(j + 1, k) = c * rj1 - s * rj;
    }
    rotateColumns(&J_(0, j), &J_(0, j + 1), n_, c, s);
  }
  --q_;
}

void DenseQpSolver::closedFormPrimalDual(const QpProblem& p) {
  // For the active set N with right-hand sides β: x = J₁R⁻ᵀβ − J₂J₂ᵀg and u = R⁻¹(R⁻ᵀβ + J₁ᵀg),
  // the minimiser of the objective on {Nᵀx = β} and its multipliers (Hx + g = Nu).
  const int q = q_;
  for (int i = 0; i < q; ++i) {  // w = R⁻ᵀβ by forward substitution on columns of R
    const auto k = static_cast<std::size_t>(i);
    const double* ri = &R_(0, i);
    double s = sideBound(p, act_id_[k], act_side_[k]);
    for (int m = 0; m < i; ++m) s -= ri[m] * z_(m);
    z_(i) = s * inv_diag_(i);
  }
  detail::transposedTimes(J_, g_, tmp_);
  if (n_ <= detail::kSmallProduct) {  // the same sums without gemv's set-up (dense_kernels.h)
    // Columns q.. of J: one past the last when every direction is active (q = n, none to add).
    const double* j2 = J_.data() + static_cast<std::ptrdiff_t>(q) * n_;
    for (int i = 0; i < n_; ++i) {
      x_(i) = detail::colSum(J_.data(), n_, i, q, z_.data());
      x_(i) -= detail::colSum(j2, n_, i, n_ - q, tmp_.data() + q);
    }
  } else {
    x_.noalias() = J_.leftCols(q) * z_.head(q);
    x_.noalias() -= J_.rightCols(n_ - q) * tmp_.tail(n_ - q);
  }
  for (int i = 0; i < q; ++i) d_(i) = z_(i) + tmp_(i);
  solveR(q);
  u_.head(q) = r_.head(q);
}

}  // namespace fictel::qp
