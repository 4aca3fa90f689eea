// Dot products of the QP solver's inner loop as plain loops (internal header).
#pragma once

#include <cstddef>

#include <Eigen/Core>

namespace fictel::qp::detail {

/// Σ a_j·b_j in the order of Eigen 3.4's row-major gemv kernel (the product Jᵀ·v of a column-major
/// J): the even and the odd terms in two sums (the two lanes of an SSE2 packet), added, then an odd
/// last term. With the project's flags (x86-64 baseline, SSE2 packets of two doubles) each entry of
/// `d = J.transpose() * v` is laneDot(J.col(i), v) bit for bit (checked on every output of the
/// solver over the Maros–Meszaros set and 10 000 random problems); with wider packets the two
/// differ by rounding only.
inline double laneDot(const double* a, const double* b, int n) {
  double s0 = 0.0, s1 = 0.0;
  int j = 0;
  for (; j + 2 <= n; j += 2) {
    s0 += a[j] * b[j];
    s1 += a[j + 1] * b[j + 1];
  }
  double s = s0 + s1;
  if (j < n) s += a[j] * b[j];
  return s;
}

/// Multipliers r_j at or below this fraction of max|r| are taken as rounding noise, not as a
/// constraint that could give way; an exact zero would turn rounding into huge dual steps.
inline constexpr double kRatioTestRelTol = 1e-12;

/// H is factored as is when every Cholesky pivot exceeds this fraction of max_i H_ii.
inline constexpr double kDefinitePivotRel = 1e-12;

/// Up to this many variables a problem solved cold takes the small-problem path
/// (small_problem_path.cpp; Settings::small_problem_path).
inline constexpr int kSmallPathMaxVars = 6;

/// Up to this many variables the solver's matrix-vector products run as the plain loops below:
/// Eigen's gemv costs more in per-call set-up than the product of a few entries (HS21, n = 2).
inline constexpr int kSmallProduct = 6;

/// Σ_j a[i + j·ld]·x[j], from 0 over the columns in order: entry i of Eigen 3.4's column-major gemv
/// (fewer than 128 columns) before it is scaled and added to the destination, so `y = A·x` is
/// colSum(A, i) and `y -= A·x` is y_i − colSum(A, i) bit for bit. The sum is never −0.
inline double colSum(const double* a, int ld, int i, int cols, const double* x) {
  double c = 0.0;
  for (int j = 0; j < cols; ++j) c += a[i + j * ld] * x[j];
  return c;
}

/// Rotates the column pair (a, b) of length n: a ← c·a + s·b, b ← −s·a + c·b (a Givens rotation
/// of two columns of J).
inline void rotateColumns(double* a, double* b, int n, double c, double s) {
  for (int i = 0; i < n; ++i) {
    const double ai = a[i];
    const double bi = b[i];
    a[i] = c * ai + s * bi;
    b[i] = c * bi - s * ai;
  }
}

/// out = Jᵀv for the n×n matrix J: laneDot per column for small n, Eigen's gemv otherwise (for
/// n = 1 Eigen takes a dot product instead).
inline void transposedTimes(const Eigen::MatrixXd& J, const Eigen::VectorXd& v,
                            Eigen::VectorXd& out) {
  const auto n = static_cast<int>(J.rows());
  if (n > kSmallProduct || n == 1) {
    out.noalias() = J.transpose() * v;
    return;
  }
  for (int i = 0; i < n; ++i) out(i) = laneDot(&J(0, i), v.data(), n);
}

/// out = J[:, q:n)·v[q:n), the primal step direction of the dual method.
inline void trailingTimes(const Eigen::MatrixXd& J, int q, const Eigen::VectorXd& v,
                          Eigen::VectorXd& out) {
  const auto n = static_cast<int>(J.rows());
  if (n > kSmallProduct) {
    out.noalias() = J.rightCols(n - q) * v.tail(n - q);
    return;
  }
  // Columns q.. of J: one past the last when q = n (nothing to add; &J(0, n) would be out of
  // range).
  const double* j2 = J.data() + static_cast<std::ptrdiff_t>(q) * n;
  for (int i = 0; i < n; ++i) out(i) = colSum(j2, n, i, n - q, v.data() + q);
}

}  // namespace fictel::qp::detail
