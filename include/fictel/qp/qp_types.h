// Settings, status codes and the per-solve report of the dense QP solver.
#pragma once

namespace fictel::qp {

/// What a solve found. Only `optimal` and `infeasible` are claims, and both are checked before they
/// are returned: `optimal` after the KKT residuals of the returned point were measured within
/// Settings::optimality_tol, `infeasible` after the Farkas certificate was verified.
enum class SolveStatus {
  optimal,          ///< Verified KKT point: a minimiser.
  infeasible,       ///< Verified Farkas certificate in the duals: no point meets the constraints.
  iteration_limit,  ///< Settings::max_iterations (or max_proximal_iterations) were not enough.
  non_convex,       ///< H is not positive semidefinite (or semidefinite with proximal_rho = 0).
  invalid_input,    ///< Wrong sizes, NaN/Inf in the data, l > u, lb > ub, or not configured.
  inaccurate,       ///< A point was found but, after refinement, its residuals (in the report)
                    ///< still exceed the tolerances, or an infeasibility certificate failed its
                    ///< check. No claim is made.
};

inline constexpr int kNumSolveStatuses = 6;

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
  /// The check before `optimal`: every active constraint within optimality_tol·(1 + ‖x‖∞) of its
  /// side (unit normals), and ‖Hx + g + Aᵀy_eq + Cᵀy_in + y_bd‖∞ ≤ optimality_tol·(1 + s) with s
  /// the largest of ‖Hx‖∞, ‖g‖∞ and ‖Nᵀy‖∞. (Inactive constraints are held to primal_tol.)
  double optimality_tol = 1e-9;
  /// Semidefinite H: when a Cholesky pivot of H is not above 1e-12·max_i H_ii (H numerically
  /// singular), the solver checks that H is positive semidefinite and runs proximal-point
  /// iterations on H + ρI, ρ = proximal_rho·max_i H_ii, re-centring the proximal term on each
  /// iterate: they converge to a minimiser of the original problem (not of a regularised one).
  /// 0 refuses semidefinite H with non_convex. H = 0 (a linear program) is always refused.
  double proximal_rho = 1e-6;
  /// Cap on proximal re-centrings per solve; 0 picks 200 + 10·n_vars.
  int max_proximal_iterations = 0;
  /// Recompute the report's KKT residuals from scratch with computeKktResiduals() after an optimal
  /// solve (O(n² + n·m)) instead of reusing what the check before `optimal` measured: the
  /// stationarity and active-set residuals exactly, the inactive rows from the final scan.
  bool compute_kkt_residuals = false;
  /// Problems of at most 6 variables solved without warm start take a compact path: the same
  /// method, tolerances and check before `optimal` in one body (a solve there is 0.1–0.3 µs and the
  /// general path's fixed costs were a third of it); any problem it does not solve cleanly is
  /// solved again on the general path. false: always the general path (the tests compare them).
  bool small_problem_path = true;
};

/// What one solve did and how good its answer is. Objective and residuals are filled whenever a
/// point is returned (optimal, iteration_limit, inaccurate); residuals are absolute ∞-norms (see
/// computeKktResiduals()) of the returned x and duals, measured after the solve.
struct SolveReport {
  SolveStatus status = SolveStatus::invalid_input;
  int iterations = 0;           ///< Active-set changes chosen by the dual method (adds + drops).
  int factor_updates = 0;       ///< Givens updates of the factorisation, warm-start adds included.
  int active_set_size = 0;      ///< Active constraints at the end (equalities included).
  int proximal_iterations = 0;  ///< Re-centrings of the proximal term (0: H was definite).
  int refinements = 0;          ///< Re-factorisations after a failed check (0 on a clean solve).
  bool small_problem_path = false;  ///< Solved on the small-problem path (Settings).
  double objective = 0.0;           ///< ½xᵀHx + gᵀx at the returned x (original H).
  double stationarity = 0.0;        ///< ‖Hx + g + Aᵀy_eq + Cᵀy_in + y_bd‖∞
  double primal_feasibility = 0.0;  ///< largest violation of A x = b, l ≤ Cx ≤ u, lb ≤ x ≤ ub
  double dual_feasibility = 0.0;    ///< largest dual on a side that is infinite (wrong sign)
  double complementarity = 0.0;     ///< largest |y_j|·(distance of row j to the side y_j pushes)
  const char* message = "";  ///< Static text: the offending field on invalid_input, the failed
                             ///< check on inaccurate.
};

}  // namespace fictel::qp
