// Cholesky H = LLᵀ (or H + ρI in proximal mode), the semidefiniteness test that decides between
// the two, and the starting basis J = L⁻ᵀ of the Goldfarb–Idnani method.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fictel/qp/dense_qp_solver.h>

#include "dense_kernels.h"

namespace fictel::qp {

namespace {

// Schur-complement pivots down to −kSemidefiniteTolRel·max_i H_ii count as rounding of a zero
// eigenvalue (the MM set's semidefinite Hessians leave pivots of ~1e-13 relative).
constexpr double kSemidefiniteTolRel = 1e-9;

// The envelope of H's lower triangle, which its Cholesky factor keeps (no fill outside it):
// first[i], the first column of row i's nonzeros (the diagonal at the latest), and end[j], one
// past the last row whose envelope reaches column j. L(i, j) = 0 for j < first[i] and for
// i ≥ end[j]. A dense H gives first = 0, end = n: the loops below then run as over a dense
// matrix; a block-diagonal one (the two-arm MA's) never touches the zero blocks.
void envelope(const Eigen::MatrixXd& h, int* first, int* end) {
  const auto n = static_cast<int>(h.rows());
  for (int i = 0; i < n; ++i) {
    int f = 0;
    while (f < i && h(i, f) == 0.0) ++f;
    first[i] = f;
    end[i] = i + 1;
  }
  for (int i = 0; i < n; ++i) end[first[i]] = std::max(end[first[i]], i + 1);
  for (int j = 1; j < n; ++j) end[j] = std::max(end[j], end[j - 1]);
}

// Left-looking column Cholesky of H + δI into the lower triangle of L (column-major, contiguous
// axpys; for large n) within H's envelope (rows of column j past end[j] are left as they were),
// with inv_pivot[j] = 1/L(j, j). False when a pivot is not above min_pivot (NaN included).
bool choleskyByColumns(const Eigen::MatrixXd& h, double delta, double min_pivot, const int* first,
                       const int* end, Eigen::MatrixXd& L, double* inv_pivot) {
  const auto n = static_cast<int>(h.rows());
  for (int j = 0; j < n; ++j) {
    double* lj = &L(0, j);
    const int e = end[j];
    for (int i = j; i < e; ++i) lj[i] = h(i, j);
    lj[j] += delta;
    for (int k = first[j]; k < j; ++k) {  // L(j, k) = 0 left of row j's envelope
      const double* lk = &L(0, k);
      const double f = lk[j];
      if (f == 0.0) continue;
      const int ek = end[k];  // ≤ e; column k is zero below it
      for (int i = j; i < ek; ++i) lj[i] -= f * lk[i];
    }
    if (!(lj[j] > min_pivot)) return false;
    const double piv = std::sqrt(lj[j]);
    lj[j] = piv;
    const double inv = 1.0 / piv;
    inv_pivot[j] = inv;
    for (int i = j + 1; i < e; ++i) lj[i] *= inv;
  }
  return true;
}

// The same factor with each entry a dot product of two rows of L (Crout): L(i, j) = (H(i, j) −
// Σ_k L(i, k)·L(j, k))/L(j, j) over max(first[i], first[j]) ≤ k < j — the same terms in the same
// order, so the same bits (zeros outside the envelope are exact). The axpy form keeps column j in
// memory across k, so each update waits for the store of the one before; here the sums stay in
// registers and a column's entries are independent: 2.3× faster at n = 7, 2.1× at n = 14, 2.4×
// on the two-arm MA's block-diagonal 14 × 14 (timed alone); even at n = 30, slower above.
bool choleskyByDots(const Eigen::MatrixXd& h, double delta, double min_pivot, const int* first,
                    const int* end, Eigen::MatrixXd& L, double* inv_pivot) {
  const auto n = static_cast<int>(h.rows());
  for (int j = 0; j < n; ++j) {
    const int fj = first[j];
    double d = h(j, j) + delta;
    for (int k = fj; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > min_pivot)) return false;
    const double piv = std::sqrt(d);
    L(j, j) = piv;
    const double inv = 1.0 / piv;
    inv_pivot[j] = inv;
    const int e = end[j];
    for (int i = j + 1; i < e; ++i) {
      double s = h(i, j);
      for (int k = std::max(first[i], fj); k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inv;
    }
  }
  return true;
}

// Up to this many variables the dot-product forms of the factor and of L⁻ᵀ (measured faster up
// to n = 30; at n = 50–85 the strided rows make them slower).
constexpr int kDotFormMaxVars = 32;

bool cholesky(const Eigen::MatrixXd& h, double delta, double min_pivot, const int* first,
              const int* end, Eigen::MatrixXd& L, double* inv_pivot) {
  return h.rows() <= kDotFormMaxVars
             ? choleskyByDots(h, delta, min_pivot, first, end, L, inv_pivot)
             : choleskyByColumns(h, delta, min_pivot, first, end, L, inv_pivot);
}

// Right-looking elimination on the lower triangle of H (in S) that treats a pivot within ±tol as
// a zero eigenvalue: in a positive semidefinite matrix a zero diagonal entry of a Schur complement
// has a zero row and column (|S_ij|² ≤ S_ii·S_jj), so the column is checked and skipped. False on
// a pivot below −tol or a column that proves a negative eigenvalue.
bool semidefinite(const Eigen::MatrixXd& h, double tol, Eigen::MatrixXd& S) {
  const auto n = static_cast<int>(h.rows());
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) S(i, j) = h(i, j);
  }
  for (int j = 0; j < n; ++j) {
    const double d = S(j, j);
    if (!(d >= -tol)) return false;
    if (d <= tol) {
      for (int i = j + 1; i < n; ++i) {
        const double sij = S(i, j);
        if (sij * sij > 4.0 * tol * std::max(S(i, i), tol)) return false;
      }
      continue;
    }
    const double inv_sqrt = 1.0 / std::sqrt(d);
    for (int i = j + 1; i < n; ++i) S(i, j) *= inv_sqrt;
    for (int k = j + 1; k < n; ++k) {
      const double f = S(k, j);
      if (f == 0.0) continue;
      for (int i = k; i < n; ++i) S(i, k) -= f * S(i, j);
    }
  }
  return true;
}

// J = L⁻ᵀ, column k of L⁻¹ by forward substitution in axpy form (contiguous columns of L, no
// reductions, so it vectorises), stored as row k of J. For large n. J is upper triangular.
// inv_diag[j] = 1/L(j, j) and end[] as cholesky() left and used them.
void invertTransposedByColumns(const Eigen::MatrixXd& L, const int* end, Eigen::MatrixXd& J,
                               double* x, const double* inv_diag) {
  const auto n = static_cast<int>(L.rows());
  for (int k = 0; k < n; ++k) {
    // Column k of L⁻¹ is zero from `reach` on: the rows the envelopes of the columns it has
    // touched end before (past a block of a block-diagonal L, nothing is left to substitute).
    int reach = end[k];
    for (int i = k; i < reach; ++i) x[i] = 0.0;
    x[k] = 1.0;
    for (int j = k; j < reach; ++j) {
      const double* lj = &L(0, j);
      const double v = x[j] * inv_diag[j];
      x[j] = v;
      if (v == 0.0) continue;
      const int e = end[j];
      for (int i = reach; i < e; ++i) x[i] = 0.0;  // rows newly reached start at zero
      reach = std::max(reach, e);
      for (int i = j + 1; i < e; ++i) x[i] -= v * lj[i];
    }
    for (int i = k; i < reach; ++i) J(k, i) = x[i];
    for (int i = reach; i < n; ++i) J(k, i) = 0.0;
  }
}

// The same J by columns of J, each entry a dot product: J(r, i) = −(1/L(i, i))·Σ_j L(i, j)·J(r, j)
// over first[i] ≤ j < i (L(i, j) = 0 left of row i's envelope). The axpy form above keeps its
// running column in memory, so every step waits for the store of the step before; these sums
// stay in registers and are independent of each other: 3.5× faster at n = 7, 2.6× at n = 14,
// 2× on the two-arm MA's block-diagonal 14 × 14 (timed alone); slower above ~50 (strided rows).
// Rows above the start of i's block are zero (L is block diagonal along H's envelope; a block
// starts at b when no row reaches column b − 1 from b on: end[b − 1] = b): written as such, not
// summed (the two-arm MA's 8 + 6 blocks).
void invertTransposedByDots(const Eigen::MatrixXd& L, const int* first, const int* end,
                            Eigen::MatrixXd& J, const double* inv_diag) {
  const auto n = static_cast<int>(L.rows());
  int block = 0;
  for (int i = 0; i < n; ++i) {
    if (i > 0 && end[i - 1] == i) block = i;
    const double inv_i = inv_diag[i];
    const int f = first[i];
    double* ji = &J(0, i);
    for (int r = 0; r < block; ++r) ji[r] = 0.0;
    for (int r = block; r < i; ++r) {
      double s = 0.0;
      for (int j = std::max(r, f); j < i; ++j) s += L(i, j) * J(r, j);
      ji[r] = -inv_i * s;
    }
    ji[i] = inv_i;
  }
}

void invertTransposed(const Eigen::MatrixXd& L, const int* first, const int* end,
                      Eigen::MatrixXd& J, double* x, const double* inv_diag) {
  const auto n = static_cast<int>(L.rows());
  for (int i = 0; i < n; ++i) {  // the strict lower triangle, contiguous per column
    double* ji = &J(0, i);
    for (int r = i + 1; r < n; ++r) ji[r] = 0.0;
  }
  if (n <= kDotFormMaxVars) {
    invertTransposedByDots(L, first, end, J, inv_diag);
  } else {
    invertTransposedByColumns(L, end, J, x, inv_diag);
  }
}

}  // namespace

bool DenseQpSolver::factorHessian(const QpProblem& p) {
  const int n = n_;
  max_diag_ = 0.0;
  for (int i = 0; i < n; ++i) max_diag_ = std::max(max_diag_, std::abs(p.H(i, i)));
  rho_ = 0.0;
  const double floor =
      std::max(detail::kDefinitePivotRel, n * std::numeric_limits<double>::epsilon()) * max_diag_;
  envelope(p.H, envelope_first_.data(), envelope_end_.data());
  // R_ is free until a constraint is added: it holds L.
  if (max_diag_ > 0.0 &&
      cholesky(p.H, 0.0, floor, envelope_first_.data(), envelope_end_.data(), R_, d_.data())) {
    // d_ is free scratch before the first step
    invertTransposed(R_, envelope_first_.data(), envelope_end_.data(), J_, tmp_.data(), d_.data());
    return true;
  }
  if (!(settings_.proximal_rho > 0.0) || !(max_diag_ > 0.0)) return false;
  if (!semidefinite(p.H, kSemidefiniteTolRel * max_diag_, J_)) return false;
  return factorShifted(p, settings_.proximal_rho * max_diag_);
}

bool DenseQpSolver::factorShifted(const QpProblem& p, double rho) {
  rho_ = rho;
  // The envelope is this solve's H's: factorHessian() found it before any refactor().
  // For H ⪰ 0 every pivot of H + ρI is ≥ ρ; ρ/2 leaves room for rounding.
  if (!cholesky(p.H, rho, 0.5 * rho, envelope_first_.data(), envelope_end_.data(), R_, d_.data())) {
    return false;
  }
  invertTransposed(R_, envelope_first_.data(), envelope_end_.data(), J_, tmp_.data(), d_.data());
  return true;
}

}  // namespace fictel::qp
