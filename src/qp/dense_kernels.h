// Dot products of the QP solver's inner loop as plain loops (internal header).
#pragma once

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

}  // namespace fictel::qp::detail
