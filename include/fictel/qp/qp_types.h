// Settings, status codes and the per-solve report of the dense QP solver.
#pragma once

namespace fictel::qp {

enum class SolveStatus {
  optimal,          ///< KKT point found within the tolerances.
  infeasible,       ///< The constraints admit no point; the duals hold a Farkas certificate.
  iteration_limit,  ///< Settings::max_iterations active-set changes were not enough.
  non_convex,       ///< H (plus the regularisation) is not positive definite.
  invalid_input,    ///< Wrong sizes, NaN/Inf in the data, l > u, lb > ub, or not configured.
};

const char* toString(SolveStatus status);

struct Settings {
  /// Cap on active-set changes (adds + drops) per solve; 0 picks 10·(2·n_vars + n_eq + n_ineq).
  int max_iterations = 0;
  /// Start from the active set of the previous optimal solve (see DenseQpSolver::solve()).
  bool warm_start = false;
  /// A constraint counts as violated when its distance to the feasible side, measured along the
  /// unit row normal, exceeds primal_tol·(1 + ‖x‖∞).
  double primal_tol = 1e-10;
  /// A constraint is linearly dependent on the active set when the part of its normal outside the
  /// active span, in the H⁻¹ metric, is below dependency_tol times its full H⁻¹-norm.
  double dependency_tol = 1e-10;
  /// With δ = hessian_regularization·max_i H_ii: H is factored as is when every Cholesky pivot is
  /// above δ (and above n·ε·max_i H_ii); otherwise H + δI is factored instead, which makes a
  /// positive semidefinite H definite (the solution then minimises the objective plus ½δ‖x‖²). A
  /// pivot of H + δI below δ/2, or any failure when δ = 0, returns non_convex.
  double hessian_regularization = 1e-12;
  /// Compute the KKT residuals of the report after an optimal or iteration_limit solve
  /// (O(n² + n·m), well under 1 µs at n = 14).
  bool compute_kkt_residuals = true;
};

/// What one solve did and how good its answer is. Objective and residuals are filled on optimal
/// and iteration_limit; residuals are absolute ∞-norms (see computeKktResiduals()) computed from
/// the returned x and duals after the solve.
struct SolveReport {
  SolveStatus status = SolveStatus::invalid_input;
  int iterations = 0;       ///< Active-set changes chosen by the dual method (adds + drops).
  int factor_updates = 0;   ///< Givens updates of the factorisation, warm-start adds included.
  int active_set_size = 0;  ///< Active constraints at the end (equalities included).
  double objective = 0.0;   ///< ½xᵀHx + gᵀx at the returned x (original H, no regularisation).
  double stationarity = 0.0;        ///< ‖Hx + g + Aᵀy_eq + Cᵀy_in + y_bd‖∞
  double primal_feasibility = 0.0;  ///< largest violation of A x = b, l ≤ Cx ≤ u, lb ≤ x ≤ ub
  double dual_feasibility = 0.0;    ///< largest dual on a side that is infinite (wrong sign)
  double complementarity = 0.0;     ///< largest |y_j|·(distance of row j to the side y_j pushes)
  const char* message = "";         ///< Static text naming the offending field on invalid_input.
};

}  // namespace fictel::qp
