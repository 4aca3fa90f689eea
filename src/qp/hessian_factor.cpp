// Cholesky H + δI = LLᵀ and the starting basis J = L⁻ᵀ of the Goldfarb–Idnani method.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fictel/qp/dense_qp_solver.h>

namespace fictel::qp {

namespace {

// Left-looking column Cholesky of H + δI into the lower triangle of L (column-major, contiguous
// axpys). False when a pivot is not above min_pivot (NaN included).
bool cholesky(const Eigen::MatrixXd& h, double delta, double min_pivot, Eigen::MatrixXd& L) {
  const auto n = static_cast<int>(h.rows());
  for (int j = 0; j < n; ++j) {
    double* lj = &L(0, j);
    for (int i = j; i < n; ++i) lj[i] = h(i, j);
    lj[j] += delta;
    for (int k = 0; k < j; ++k) {
      const double* lk = &L(0, k);
      const double f = lk[j];
      for (int i = j; i < n; ++i) lj[i] -= f * lk[i];
    }
    if (!(lj[j] > min_pivot)) return false;
    const double piv = std::sqrt(lj[j]);
    lj[j] = piv;
    const double inv = 1.0 / piv;
    for (int i = j + 1; i < n; ++i) lj[i] *= inv;
  }
  return true;
}

}  // namespace

bool DenseQpSolver::factorHessian(const QpProblem& p) {
  const int n = n_;
  double max_diag = 0.0;
  for (int i = 0; i < n; ++i) max_diag = std::max(max_diag, std::abs(p.H(i, i)));
  const double delta = settings_.hessian_regularization * max_diag;
  const double eps_floor = n * std::numeric_limits<double>::epsilon() * max_diag;
  // R_ is free until a constraint is added: it holds L. H itself is used when every pivot is
  // above δ; otherwise H is numerically semidefinite (or worse) and H + δI is factored, whose
  // pivots are all ≥ δ when H ⪰ 0 (δ/2 leaves room for rounding).
  Eigen::MatrixXd& L = R_;
  if (!cholesky(p.H, 0.0, std::max(delta, eps_floor), L)) {
    if (delta <= 0.0 || !cholesky(p.H, delta, 0.5 * delta, L)) return false;
  }

  // J = L⁻ᵀ: column k of L⁻¹ by forward substitution in axpy form (contiguous columns of L, no
  // reductions, so it vectorises), stored as row k of J. J is upper triangular.
  J_.setZero();
  double* x = tmp_.data();
  double* inv_diag = d_.data();  // free scratch before the first step
  for (int j = 0; j < n; ++j) inv_diag[j] = 1.0 / L(j, j);
  for (int k = 0; k < n; ++k) {
    for (int i = k; i < n; ++i) x[i] = 0.0;
    x[k] = 1.0;
    for (int j = k; j < n; ++j) {
      const double* lj = &L(0, j);
      const double v = x[j] * inv_diag[j];
      x[j] = v;
      for (int i = j + 1; i < n; ++i) x[i] -= v * lj[i];
    }
    for (int i = k; i < n; ++i) J_(k, i) = x[i];
  }
  return true;
}

}  // namespace fictel::qp
