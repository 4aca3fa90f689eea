// Unit tests of DenseQpSolver contracts: closed-form cases, sides of two-sided rows, statuses,
// input validation and warm start.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>
#include <fictel/qp/kkt_residuals.h>

namespace fictel::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd randomSpd(std::mt19937& rng, int n) {
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::MatrixXd m(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m(i, j) = nd(rng);
  return m.transpose() * m / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

Eigen::VectorXd randomVec(std::mt19937& rng, int n, double scale = 1.0) {
  std::normal_distribution<double> nd(0.0, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = nd(rng);
  return v;
}

double relErr(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / (1.0 + b.lpNorm<Eigen::Infinity>());
}

TEST(DenseQp, UnconstrainedSolutionIsMinusHInverseG) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 1 + trial % 40;
    QpProblem p(n, 0, 0);
    p.H = randomSpd(rng, n);
    p.g = randomVec(rng, n, 3.0);
    DenseQpSolver solver;
    EXPECT_TRUE(solver.configure(n, 0, 0).ok());
    Eigen::VectorXd x(n);
    SolveReport rep;
    ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
    const Eigen::VectorXd expected = -p.H.ldlt().solve(p.g);
    EXPECT_LE(relErr(x, expected), 1e-11) << "n=" << n;
    EXPECT_EQ(rep.iterations, 0);
    EXPECT_EQ(rep.active_set_size, 0);
    EXPECT_NEAR(rep.objective, 0.5 * p.g.dot(expected), 1e-10 * (1.0 + std::abs(rep.objective)));
    EXPECT_LE(rep.stationarity, 1e-10 * (1.0 + p.g.lpNorm<Eigen::Infinity>()));
  }
}

TEST(DenseQp, EqualityOnlyMatchesKktSolve) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 2 + trial % 30;
    const int me = 1 + trial % (n - 1);
    QpProblem p(n, me, 0);
    p.H = randomSpd(rng, n);
    p.g = randomVec(rng, n);
    p.A = Eigen::MatrixXd::NullaryExpr(me, n, [&] { return randomVec(rng, 1)(0); });
    p.b = randomVec(rng, me);
    // [H Aᵀ; A 0][x; y] = [−g; b] is stationarity Hx + g + Aᵀy = 0 plus Ax = b.
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + me, n + me);
    kkt.topLeftCorner(n, n) = p.H;
    kkt.topRightCorner(n, me) = p.A.transpose();
    kkt.bottomLeftCorner(me, n) = p.A;
    Eigen::VectorXd rhs(n + me);
    rhs << -p.g, p.b;
    const Eigen::VectorXd sol = kkt.fullPivLu().solve(rhs);
    DenseQpSolver solver;
    EXPECT_TRUE(solver.configure(n, me, 0).ok());
    Eigen::VectorXd x(n);
    SolveReport rep;
    ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
    EXPECT_LE(relErr(x, sol.head(n)), 1e-9) << "n=" << n << " me=" << me;
    EXPECT_LE(relErr(solver.dualEq(), sol.tail(me)), 1e-8);
    EXPECT_EQ(rep.active_set_size, me);
  }
}

TEST(DenseQp, DiagonalHessianWithBoundsIsTheClampedMinimum) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> ud(0.1, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 14;
    QpProblem p(n, 0, 0);
    Eigen::VectorXd h(n);
    for (int i = 0; i < n; ++i) h(i) = ud(rng);
    p.H = h.asDiagonal();
    p.g = randomVec(rng, n, 2.0);
    for (int i = 0; i < n; ++i) {
      p.lb(i) = i % 3 == 0 ? -kInf : -0.5;
      p.ub(i) = i % 4 == 0 ? kInf : 0.3;
    }
    DenseQpSolver solver;
    EXPECT_TRUE(solver.configure(n, 0, 0).ok());
    Eigen::VectorXd x(n);
    SolveReport rep;
    ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
    const Eigen::VectorXd expected = (-p.g.cwiseQuotient(h)).cwiseMax(p.lb).cwiseMin(p.ub);
    EXPECT_LE(relErr(x, expected), 1e-12);
    for (int i = 0; i < n; ++i) {
      const double free_min = -p.g(i) / h(i);
      const int expected_side = free_min < p.lb(i) ? 1 : free_min > p.ub(i) ? -1 : 0;
      EXPECT_EQ(solver.boundSide(i), expected_side);
      // y_bd = −(h x + g): negative on the lower bound, positive on the upper one.
      EXPECT_NEAR(solver.dualBounds()(i), -(h(i) * x(i) + p.g(i)), 1e-12);
    }
  }
}

TEST(DenseQp, TwoSidedRowSidesAndSigns) {
  // min ½‖x − c‖² with 1 ≤ x₀ + x₁ ≤ 2: the row rests on the side nearest to c.
  QpProblem p(2, 0, 1);
  p.H.setIdentity();
  p.C << 1.0, 1.0;
  p.l << 1.0;
  p.u << 2.0;
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(2, 0, 1).ok());
  Eigen::VectorXd x(2);
  SolveReport rep;
  p.g << -3.0, -3.0;  // c = (3, 3): above, row at u
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  EXPECT_NEAR(x(0) + x(1), 2.0, 1e-14);
  EXPECT_EQ(solver.rowSide(0), -1);
  EXPECT_NEAR(solver.dualIneq()(0), 2.0, 1e-14);  // x − c + y·(1,1) = 0 with x = (1,1)
  p.g << 1.0, 1.0;                                // c = (−1, −1): below, row at l
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  EXPECT_NEAR(x(0) + x(1), 1.0, 1e-14);
  EXPECT_EQ(solver.rowSide(0), 1);
  EXPECT_NEAR(solver.dualIneq()(0), -1.5, 1e-14);
  p.g << -0.7, -0.7;  // c inside
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  EXPECT_EQ(solver.rowSide(0), 0);
  EXPECT_EQ(solver.dualIneq()(0), 0.0);
}

TEST(DenseQp, RowWithEqualSidesActsAsEquality) {
  std::mt19937 rng(14);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 10, m = 4;
    QpProblem as_eq(n, m, 0), as_row(n, 0, m);
    as_eq.H = as_row.H = randomSpd(rng, n);
    as_eq.g = as_row.g = randomVec(rng, n);
    as_eq.A = as_row.C = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return randomVec(rng, 1)(0); });
    as_eq.b = as_row.l = as_row.u = randomVec(rng, m);
    DenseQpSolver s_eq, s_row;
    EXPECT_TRUE(s_eq.configure(n, m, 0).ok());
    EXPECT_TRUE(s_row.configure(n, 0, m).ok());
    Eigen::VectorXd x_eq(n), x_row(n);
    SolveReport rep;
    ASSERT_EQ(s_eq.solve(as_eq, x_eq, rep), SolveStatus::optimal);
    ASSERT_EQ(s_row.solve(as_row, x_row, rep), SolveStatus::optimal);
    EXPECT_LE(relErr(x_row, x_eq), 1e-10);
    EXPECT_LE(relErr(s_row.dualIneq(), s_eq.dualEq()), 1e-9);
  }
}

TEST(DenseQp, InfeasibleRowsGiveACertificate) {
  // x₀ + x₁ ≥ 1 and x₀ + x₁ ≤ 0.5 written as two rows: y = (−1, 1)/1 certifies it.
  QpProblem p(2, 0, 2);
  p.H.setIdentity();
  p.C << 1.0, 1.0, 2.0, 2.0;
  p.l << 1.0, -kInf;
  p.u << kInf, 1.0;
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(2, 0, 2).ok());
  Eigen::VectorXd x(2);
  SolveReport rep;
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::infeasible);
  const Eigen::VectorXd y = solver.dualIneq();
  EXPECT_NEAR((p.C.transpose() * y).norm(), 0.0, 1e-14);
  EXPECT_LT(y(0), 0.0);  // acts on l₀
  EXPECT_GT(y(1), 0.0);  // acts on u₁
  EXPECT_LT(y(0) * p.l(0) + y(1) * p.u(1), 0.0);
  EXPECT_DOUBLE_EQ(y.cwiseAbs().maxCoeff(), 1.0);
}

TEST(DenseQp, ContradictoryEqualitiesAreInfeasible) {
  QpProblem p(3, 3, 0);
  p.H.setIdentity();
  p.A << 1, 0, 0, 0, 1, 0, 1, 1, 0;
  p.b << 1, 1, 2.5;
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(3, 3, 0).ok());
  Eigen::VectorXd x(3);
  SolveReport rep;
  EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::infeasible);
  EXPECT_NEAR((p.A.transpose() * solver.dualEq()).norm(), 0.0, 1e-14);
  EXPECT_LT(p.b.dot(solver.dualEq()), 0.0);
  p.b(2) = 2.0;  // now redundant, not contradictory
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  EXPECT_NEAR(x(0), 1.0, 1e-14);
  EXPECT_NEAR(x(1), 1.0, 1e-14);
  EXPECT_EQ(rep.active_set_size, 2);  // the dependent row never enters the factorisation
}

QpProblem smallValidProblem() {
  QpProblem p(3, 1, 2);
  p.H = Eigen::Matrix3d::Identity() * 2.0;
  p.g << 1.0, -1.0, 0.5;
  p.A << 1.0, 1.0, 1.0;
  p.b << 0.5;
  p.C << 1.0, 0.0, -1.0, 0.0, 1.0, 1.0;
  p.l << -1.0, -kInf;
  p.u << 1.0, 0.2;
  p.lb.setConstant(-2.0);
  p.ub.setConstant(2.0);
  return p;
}

TEST(DenseQp, BadInputIsRejectedNotCrashed) {
  DenseQpSolver solver;
  Eigen::VectorXd x(3);
  SolveReport rep;
  EXPECT_EQ(solver.solve(smallValidProblem(), x, rep), SolveStatus::invalid_input);  // unconfigured
  EXPECT_TRUE(solver.configure(3, 1, 2).ok());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<const char*, void (*)(QpProblem&)>> corruptions = {
      {"NaN in H", [](QpProblem& p) { p.H(1, 0) = std::numeric_limits<double>::quiet_NaN(); }},
      {"Inf in H", [](QpProblem& p) { p.H(2, 2) = kInf; }},
      {"Inf in g", [](QpProblem& p) { p.g(0) = -kInf; }},
      {"NaN in A", [](QpProblem& p) { p.A(0, 2) = std::numeric_limits<double>::quiet_NaN(); }},
      {"Inf in b", [](QpProblem& p) { p.b(0) = kInf; }},
      {"NaN in C", [](QpProblem& p) { p.C(1, 1) = std::numeric_limits<double>::quiet_NaN(); }},
      {"NaN in l", [](QpProblem& p) { p.l(0) = std::numeric_limits<double>::quiet_NaN(); }},
      {"l > u", [](QpProblem& p) { p.l(1) = 0.3; }},
      {"l = +inf",
       [](QpProblem& p) {
         p.l(0) = kInf;
         p.u(0) = kInf;
       }},
      {"u = -inf",
       [](QpProblem& p) {
         p.l(1) = -kInf;
         p.u(1) = -kInf;
       }},
      {"lb > ub", [](QpProblem& p) { p.lb(2) = 3.0; }},
      {"NaN in ub", [](QpProblem& p) { p.ub(0) = std::numeric_limits<double>::quiet_NaN(); }},
      {"H wrong size", [](QpProblem& p) { p.H.resize(2, 2); }},
      {"C wrong size", [](QpProblem& p) { p.C.resize(3, 3); }},
      {"lb wrong size", [](QpProblem& p) { p.lb.resize(4); }},
  };
  for (const auto& [what, corrupt] : corruptions) {
    QpProblem p = smallValidProblem();
    corrupt(p);
    x.setConstant(nan);
    EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::invalid_input) << what;
    EXPECT_EQ(rep.status, SolveStatus::invalid_input) << what;
    EXPECT_STRNE(rep.message, "") << what;
  }
  Eigen::VectorXd wrong_x(4);
  EXPECT_EQ(solver.solve(smallValidProblem(), wrong_x, rep), SolveStatus::invalid_input);
  // The solver is still usable afterwards.
  ASSERT_EQ(solver.solve(smallValidProblem(), x, rep), SolveStatus::optimal);
  EXPECT_TRUE(x.allFinite());
  EXPECT_LE(rep.primal_feasibility, 1e-14);
}

TEST(DenseQp, ConfigureRejectsBadSettingsByName) {
  DenseQpSolver solver;
  EXPECT_EQ(solver.configure(0, 0, 0).message(), "qp.n_vars (0) must be >= 1");
  EXPECT_EQ(solver.configure(3, -1, 0).message(), "qp.n_eq (-1) must be >= 0");
  EXPECT_EQ(solver.configure(3, 0, -2).message(), "qp.n_ineq (-2) must be >= 0");
  Settings s;
  s.primal_tol = -1.0;
  EXPECT_NE(solver.configure(3, 0, 0, s).message().find("qp.settings.primal_tol"),
            std::string::npos);
  s = Settings{};
  s.proximal_rho = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(solver.configure(3, 0, 0, s).message().find("proximal_rho"), std::string::npos);
  // A refused configure changes nothing: the solver still solves as first configured.
  ASSERT_TRUE(solver.configure(2, 0, 0).ok());
  EXPECT_FALSE(solver.configure(0, 0, 0).ok());
  QpProblem p(2, 0, 0);
  p.H = Eigen::Matrix2d::Identity();
  p.g << 1.0, -2.0;
  Eigen::VectorXd x(2);
  SolveReport rep;
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  EXPECT_NEAR(x[0], -1.0, 1e-15);
  EXPECT_NEAR(x[1], 2.0, 1e-15);
}

TEST(DenseQp, NonConvexHessianIsReported) {
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(3, 1, 2).ok());
  QpProblem p = smallValidProblem();
  Eigen::VectorXd x(3);
  SolveReport rep;
  p.H(2, 2) = -1e-3;  // indefinite
  EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::non_convex);
  p.H.setZero();  // no curvature at all: δ = 0 regularises nothing
  EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::non_convex);
  // Semidefinite (rank 2) but bounded by the box: proximal iterations solve it.
  p.H = Eigen::Vector3d(2.0, 1.0, 0.0).asDiagonal();
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  EXPECT_LE(rep.stationarity, 1e-9);
  // With proximal iterations refused the same H is rejected.
  Settings s;
  s.proximal_rho = 0.0;
  EXPECT_TRUE(solver.configure(3, 1, 2, s).ok());
  EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::non_convex);
}

TEST(DenseQp, IterationLimitIsReported) {
  std::mt19937 rng(15);
  const int n = 10;
  QpProblem p(n, 0, 0);
  p.H = randomSpd(rng, n);
  p.g = randomVec(rng, n, 10.0);
  p.lb.setConstant(-0.1);
  p.ub.setConstant(0.1);
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(n, 0, 0).ok());
  Eigen::VectorXd x(n);
  SolveReport rep;
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  ASSERT_GT(rep.iterations, 2);
  Settings s;
  s.max_iterations = rep.iterations - 1;
  EXPECT_TRUE(solver.configure(n, 0, 0, s).ok());
  EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::iteration_limit);
  EXPECT_EQ(rep.iterations, s.max_iterations);
}

TEST(DenseQp, ReportResidualsMatchTheLibraryFunction) {
  const QpProblem p = smallValidProblem();
  Eigen::VectorXd x(3), scratch;
  SolveReport rep;
  // Default: the residuals the check before `optimal` measured, equal to a recomputation up to
  // the rounding of the different summation order.
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(3, 1, 2).ok());
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  KktResiduals res =
      computeKktResiduals(p, x, solver.dualEq(), solver.dualIneq(), solver.dualBounds(), scratch);
  EXPECT_NEAR(rep.stationarity, res.stationarity, 1e-14);
  EXPECT_NEAR(rep.primal_feasibility, res.primal_feasibility, 1e-14);
  EXPECT_EQ(rep.dual_feasibility, res.dual_feasibility);
  EXPECT_NEAR(rep.complementarity, res.complementarity, 1e-14);
  // compute_kkt_residuals: the library function's numbers exactly.
  Settings s;
  s.compute_kkt_residuals = true;
  EXPECT_TRUE(solver.configure(3, 1, 2, s).ok());
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  res = computeKktResiduals(p, x, solver.dualEq(), solver.dualIneq(), solver.dualBounds(), scratch);
  EXPECT_EQ(rep.stationarity, res.stationarity);
  EXPECT_EQ(rep.primal_feasibility, res.primal_feasibility);
  EXPECT_EQ(rep.dual_feasibility, res.dual_feasibility);
  EXPECT_EQ(rep.complementarity, res.complementarity);
  EXPECT_DOUBLE_EQ(rep.objective, 0.5 * x.dot(p.H * x) + p.g.dot(x));
  // A perturbed x must show up in the residuals: the check can fail.
  Eigen::VectorXd x_bad = x;
  x_bad(0) += 1e-3;
  const KktResiduals bad = computeKktResiduals(p, x_bad, solver.dualEq(), solver.dualIneq(),
                                               solver.dualBounds(), scratch);
  EXPECT_GT(bad.stationarity, 1e-4);
  EXPECT_GT(bad.primal_feasibility, 1e-4);
}

// A SEIKO-like tick sequence: the same arm problem drifting slowly (targets, limits).
TEST(DenseQp, WarmStartReducesIterationsOnPerturbedSequence) {
  std::mt19937 rng(16);
  const int n = 14, me = 6, mi = 30;
  QpProblem base(n, me, mi);
  const Eigen::MatrixXd task =
      Eigen::MatrixXd::NullaryExpr(6, n, [&] { return randomVec(rng, 1)(0); });
  base.H = task.transpose() * task + 0.05 * Eigen::MatrixXd::Identity(n, n);
  base.g = randomVec(rng, n, 2.0);
  base.A = Eigen::MatrixXd::NullaryExpr(me, n, [&] { return randomVec(rng, 1)(0); });
  base.b = randomVec(rng, me, 0.1);
  base.C = Eigen::MatrixXd::NullaryExpr(mi, n, [&] { return randomVec(rng, 1)(0); });
  base.l.setConstant(-0.3);
  base.u.setConstant(0.3);
  base.lb.setConstant(-0.15);
  base.ub.setConstant(0.15);
  DenseQpSolver cold, warm;
  Settings ws;
  ws.warm_start = true;
  EXPECT_TRUE(cold.configure(n, me, mi).ok());
  EXPECT_TRUE(warm.configure(n, me, mi, ws).ok());
  Eigen::VectorXd x_cold(n), x_warm(n);
  SolveReport rc, rw;
  long it_cold = 0, it_warm = 0;
  int active_min = n, active_max = 0;
  QpProblem p = base;
  for (int tick = 0; tick < 500; ++tick) {
    p.g = base.g + randomVec(rng, n, 0.02) + 0.3 * std::sin(0.01 * tick) * Eigen::VectorXd::Ones(n);
    p.b = base.b + randomVec(rng, me, 0.002);
    p.l = base.l + randomVec(rng, mi, 0.001);
    ASSERT_EQ(cold.solve(p, x_cold, rc), SolveStatus::optimal) << tick;
    ASSERT_EQ(warm.solve(p, x_warm, rw), SolveStatus::optimal) << tick;
    EXPECT_LE(relErr(x_warm, x_cold), 1e-9) << tick;
    EXPECT_LE(std::abs(rw.objective - rc.objective), 1e-10 * (1.0 + std::abs(rc.objective)));
    it_cold += rc.iterations;
    it_warm += rw.iterations;
    active_min = std::min(active_min, rc.active_set_size - me);
    active_max = std::max(active_max, rc.active_set_size - me);
  }
  std::printf(
      "[qp] warm start over 500 ticks: %ld iterations cold, %ld warm (%d..%d active ineq)\n",
      it_cold, it_warm, active_min, active_max);
  EXPECT_GE(active_min, 1);  // the sequence really has active inequalities to remember
  EXPECT_LT(it_warm * 3, it_cold);
  // Forgetting the warm start brings the cold count back.
  warm.resetWarmStart();
  ASSERT_EQ(warm.solve(p, x_warm, rw), SolveStatus::optimal);
  ASSERT_EQ(cold.solve(p, x_cold, rc), SolveStatus::optimal);
  EXPECT_EQ(rw.iterations, rc.iterations);
}

}  // namespace
}  // namespace fictel::qp
