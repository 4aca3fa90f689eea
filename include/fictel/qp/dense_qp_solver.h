// Dense strictly convex QP solver: the dual active-set method of Goldfarb and Idnani.
//
//   D. Goldfarb, A. Idnani, "A numerically stable dual method for solving strictly convex quadratic
//   programs", Mathematical Programming 27 (1983) 1–33.
//
// Why a dual method: it starts from the unconstrained minimum −H⁻¹g (one Cholesky of H) and adds
// the most violated constraint at each step, so a 1 kHz problem with a handful of active
// constraints needs a handful of O(n²) steps, and it never needs a feasible starting point. The
// active set is kept as J = L⁻ᵀQ with H = LLᵀ and JᵀN = [R; 0] (N: active normals, R upper
// triangular), updated with Givens rotations when a constraint enters or leaves.
//
// Constraint handling: equalities are added first and never leave. Each two-sided row l ≤ cᵀx ≤ u
// and each variable bound is ONE constraint that can be active at its lower or its upper side;
// bound normals are unit vectors, so Jᵀe_k is just row k of J (O(n) instead of O(n²)).
//
// Truthful status: before `optimal` the residuals of the returned point are measured (active
// constraints, stationarity); a failed check triggers a refinement — the factorisation rebuilt
// from H and the active set re-added, so drifted constraints are put back — and, when that is not
// enough, proximal-point iterations; `inaccurate` if the point still fails. A Farkas certificate
// is verified (residual and gap sign) before `infeasible`.
//
// Semidefinite H: proximal-point iterations on H + ρI (see Settings::proximal_rho), each inner
// problem warm-started from the previous active set and factorisation (only g changes).
//
// Small problems: at most 6 variables solved cold take a second body of the same method and check
// (small_problem_path.cpp; Settings::small_problem_path), which hands back to the general path
// anything but a clean solve.
//
// Real time: configure() allocates everything; solve() performs no heap allocation, throws nothing
// and does no I/O.
#pragma once

#include <cstdint>
#include <vector>

#include <fictel/math/status.h>
#include <fictel/qp/qp_problem.h>
#include <fictel/qp/qp_types.h>

namespace fictel::qp {

class DenseQpSolver {
 public:
  /// Sizes the workspace (allocates). Refuses, naming the field and changing nothing, sizes
  /// outside n_vars ≥ 1, n_eq ≥ 0, n_ineq ≥ 0 and settings with a tolerance that is negative or
  /// not finite or a negative iteration cap. Clears the warm start.
  Status configure(int n_vars, int n_eq, int n_ineq, const Settings& settings = {});

  /// Solves `problem` (sizes as configured) into x (size n_vars). On optimal, x is the minimiser
  /// and dualEq()/dualIneq()/dualBounds() its multipliers. On infeasible, the duals hold a Farkas
  /// certificate y (max |y| = 1): Aᵀy_eq + Cᵀy_in + y_bd = 0 while
  /// bᵀy_eq + Σ σ_[l_j,u_j](y_in_j) + Σ σ_[lb_k,ub_k](y_bd_k) < 0, with σ_[l,u](y) = max(y·l, y·u);
  /// x is the last iterate. On iteration_limit and inaccurate x is the last iterate (it may be
  /// infeasible) with its current duals, the residuals in the report. On non_convex x is zero; on
  /// invalid_input x and the duals are untouched.
  ///
  /// With Settings::warm_start, the inequality constraints active at the previous optimum (same
  /// side) are put in the factorisation first, x and the duals are computed in closed form, and
  /// constraints with a wrong-sign dual are removed before the dual iterations resume.
  SolveStatus solve(const QpProblem& problem, Eigen::Ref<Eigen::VectorXd> x, SolveReport& report);

  /// Forgets the active set remembered for the warm start.
  void resetWarmStart() { warm_count_ = 0; }

  const Eigen::VectorXd& dualEq() const { return y_eq_; }
  const Eigen::VectorXd& dualIneq() const { return y_in_; }
  const Eigen::VectorXd& dualBounds() const { return y_bd_; }
  /// Side of each inequality row at the end of the last solve: −1 upper, 0 inactive, +1 lower.
  int rowSide(int row) const { return side_[static_cast<std::size_t>(n_eq_ + row)]; }
  /// Side of each variable bound at the end of the last solve: −1 upper, 0 inactive, +1 lower.
  int boundSide(int var) const { return side_[static_cast<std::size_t>(n_eq_ + n_ineq_ + var)]; }

  int numVars() const { return n_; }
  int numEq() const { return n_eq_; }
  int numIneq() const { return n_ineq_; }
  const Settings& settings() const { return settings_; }

 private:
  // Constraint ids: [0, n_eq) equalities, [n_eq, n_eq + n_ineq) rows of C, then the n bounds.
  // The dual method sees every active constraint as nᵀx ≥ β with n = side·(row), β = side·(bound).
  enum class Kind : std::uint8_t { eq, row, bound };
  Kind kindOf(int id) const {
    if (id < n_eq_) return Kind::eq;
    return id < n_eq_ + n_ineq_ ? Kind::row : Kind::bound;
  }
  double sideBound(const QpProblem& p, int id, int side) const;  // β
  void computeStepVectors(const QpProblem& p, int id, int side);  // d = Jᵀn, r, ‖d₂‖², ‖d‖²
  // The same after a drop changed J's columns [first, last) only (n and side unchanged).
  void refreshStepVectors(int id, int side, int first, int last);
  void finishStepVectors();  // r, ‖d₂‖², ‖d‖² from d_
  // The normal behind d_ lies in the span of the active normals: its part outside the span,
  // ‖d[q:n)‖, is at most dependency_tol·‖d‖ (H⁻¹ metric). NaN counts as dependent.
  bool stepIsDependent() const {
    const double tol = settings_.dependency_tol;
    return !(d_tail_sq_ > tol * tol * d_sq_);
  }
  bool addToFactor(int id, int side);  // uses d_; false if linearly dependent
  void dropFromFactor(int pos);
  void solveR(int q);  // r_ ← R⁻¹ d_[0:q)
  void closedFormPrimalDual(const QpProblem& p);
  int selectViolated(const QpProblem& p, int& side, double& slack);
  void computeRowNorms();  // inv_norm_ from row_sq_ (C's rows: all, or lazily; see solve())
  double rowInvNorm(const QpProblem& p, int id);  // 1/‖C row‖ of constraint id, cached
  // Equalities with full steps, then the `count` listed inequalities into the factorisation and
  // the closed-form point of that active set. False (certificate written) if the equalities
  // contradict each other.
  bool initialiseActiveSet(const QpProblem& p, SolveReport& report, const int* ids,
                           const std::int8_t* sides, int count);
  void dropNegativeMultipliers(const QpProblem& p, SolveReport& report);
  enum class Inner : std::uint8_t { optimal, infeasible, iteration_limit };
  // The Goldfarb–Idnani iterations from the current dual-feasible pair until nothing is violated.
  Inner runDualIterations(const QpProblem& p, SolveReport& report);
  // Rebuilds J and R from H (+ρI) and re-adds the current active set; see initialiseActiveSet.
  enum class Refactored : std::uint8_t { ok, equalities_inconsistent, factor_failed };
  Refactored refactor(const QpProblem& p, SolveReport& report);
  enum class Check : std::uint8_t { passed, active_drift, stationarity };
  Check checkOptimality(const QpProblem& p);        // on the written duals
  bool certificateHolds(const QpProblem& p) const;  // on the written duals
  void writeCertificate(int violated_id, int violated_side);
  void writeDuals();
  // Objective and KKT residuals; `checked`: reuse what a passed checkOptimality() measured.
  void fillQuality(const QpProblem& p, SolveReport& report, bool checked);
  bool validate(const QpProblem& p,
                SolveReport& report);  // also fills row_sq_ (A; C unless lazy_row_norms_)
  // Factors H (definite: rho_ = 0) or, when H is numerically singular but semidefinite and
  // proximal_rho > 0, H + ρI (rho_ = ρ). False when H is not positive semidefinite.
  bool factorHessian(const QpProblem& p);
  bool factorShifted(const QpProblem& p, double rho);  // H + ρI, ρ > 0
  void unconstrainedMinimum();                         // x = −JJᵀg
  void storeWarmStart();
  // A problem of at most 6 variables solved cold, on the small-problem path
  // (small_problem_path.cpp): true when it solved it (optimal, checked, report filled); false
  // when the general path is needed (anything but a clean solve), having claimed nothing.
  bool solveSmall(const QpProblem& p, Eigen::Ref<Eigen::VectorXd> x, SolveReport& report);
  template <int N>  // N = n_vars: every loop over the variables has a known length
  bool solveSmallOf(const QpProblem& p, Eigen::Ref<Eigen::VectorXd> x, SolveReport& report);

  Settings settings_;
  int n_ = 0, n_eq_ = 0, n_ineq_ = 0, max_iter_ = 0;
  bool configured_ = false;

  Eigen::MatrixXd J_;  // n×n, L⁻ᵀQ
  Eigen::MatrixXd R_;  // n×n, upper triangle of the first q columns used
  Eigen::VectorXd d_, z_, r_, u_, tmp_, x_;
  Eigen::VectorXd inv_diag_;       // 1/R(j,j): the triangular solves multiply instead of divide
  Eigen::VectorXd cx_, inv_norm_;  // C·x; 1/‖row‖ for equalities and rows
  Eigen::VectorXd row_sq_;         // ‖row‖² for equalities and rows, from validate()
  Eigen::VectorXd y_eq_, y_in_, y_bd_, kkt_scratch_;
  Eigen::VectorXd g_;       // the linear term in use: g, or g − ρ·x_c in proximal mode
  Eigen::VectorXd centre_;  // x_c, the proximal centre
  double rho_ = 0.0;        // 0: H factored as is
  double max_diag_ = 0.0;   // max_i |H_ii| of the problem being solved
  int max_prox_ = 0;
  bool bounds_first_ = false;       // see selectViolated()
  bool lazy_row_norms_ = false;     // C's row norms when first needed; see solve()
  double checked_objective_ = 0.0;  // measured by the last checkOptimality()
  double checked_stationarity_ = 0.0;
  double checked_active_residual_ = 0.0;  // largest |nᵀx − β| over the active set
  double checked_complementarity_ = 0.0;
  double d_tail_sq_ = 0.0, d_sq_ = 0.0;  // ‖d[q:n)‖², ‖d‖²
  int q_ = 0;                            // active constraints
  int q_eq_ = 0;  // active equalities: always positions [0, q_eq_) since they come first and stay
  std::vector<int> act_id_;            // position → constraint id
  std::vector<std::int8_t> act_side_;  // position → side (+1 lower, −1 upper; eq: ±1 too)
  std::vector<std::int8_t> side_;      // constraint id → side, 0 inactive
  std::vector<int> warm_id_;
  std::vector<std::int8_t> warm_side_;
  int warm_count_ = 0;
  std::vector<int> envelope_first_, envelope_end_;  // H's envelope (hessian_factor.cpp)
  std::vector<int> restart_id_;                     // the active set kept across a refactor()
  std::vector<std::int8_t> restart_side_;
};

}  // namespace fictel::qp
