// The solver's claims are checked before they are made: `optimal` only for a point whose KKT
// residuals (of the original problem) are within tolerance, `infeasible` only with a verified
// certificate; semidefinite H is solved to the true minimiser by proximal-point iterations, and an
// indefinite H is refused.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>

#include "kkt_check.h"
#include "random_qp.h"

namespace fictel::qp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Random positive semidefinite H of rank r: MᵀM with M r×n.
Eigen::MatrixXd randomSemidefinite(std::mt19937& rng, int n, int r) {
  std::normal_distribution<double> nd(0.0, 1.0);
  const Eigen::MatrixXd m = Eigen::MatrixXd::NullaryExpr(r, n, [&] { return nd(rng); });
  return m.transpose() * m;
}

TEST(DenseQpTruthfulStatus, SemidefiniteProblemsReachTheTrueMinimiser) {
  // Rank-deficient H (rank n/2, or 0 on some variables), a box keeping the problem bounded, rows
  // through a known feasible point. The KKT conditions with the ORIGINAL H certify a minimiser of
  // a convex problem; a fixed regularisation would leave stationarity residuals of order δ‖x‖.
  std::mt19937 rng(314);
  int solved = 0, proximal = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 4 + trial % 30;
    const int rank = trial % 5 == 0 ? 0 : n / 2;
    const int n_eq = trial % 3, n_in = 2 + trial % 20;
    QpProblem p(n, n_eq, n_in);
    p.H = rank > 0 ? randomSemidefinite(rng, n, rank) : Eigen::MatrixXd::Zero(n, n);
    if (rank == 0) p.H(0, 0) = 1.0;  // one curved variable: otherwise H = 0, a refused LP
    std::normal_distribution<double> nd(0.0, 1.0);
    p.g = Eigen::VectorXd::NullaryExpr(n, [&] { return 3.0 * nd(rng); });
    const Eigen::VectorXd x_f = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.5 * nd(rng); });
    p.A = Eigen::MatrixXd::NullaryExpr(n_eq, n, [&] { return nd(rng); });
    p.b = p.A * x_f;
    p.C = Eigen::MatrixXd::NullaryExpr(n_in, n, [&] { return nd(rng); });
    p.l = p.C * x_f - Eigen::VectorXd::Constant(n_in, 0.5);
    p.u.setConstant(kInf);
    p.lb.setConstant(-2.0);
    p.ub.setConstant(2.0);
    p.lb = p.lb.cwiseMin(x_f);
    p.ub = p.ub.cwiseMax(x_f);
    DenseQpSolver solver;
    EXPECT_TRUE(solver.configure(n, n_eq, n_in).ok());
    Eigen::VectorXd x(n);
    SolveReport rep;
    const SolveStatus st = solver.solve(p, x, rep);
    ASSERT_EQ(st, SolveStatus::optimal) << "trial " << trial << " " << rep.message;
    const ScaledKkt kkt = scaledKkt(p, x, solver.dualEq(), solver.dualIneq(), solver.dualBounds());
    EXPECT_LE(kkt.worst(), 1e-8) << "trial " << trial;
    ++solved;
    proximal += rep.proximal_iterations > 0;
  }
  EXPECT_EQ(solved, 400);
  EXPECT_GT(proximal, 300);  // the semidefinite path was the one exercised
}

TEST(DenseQpTruthfulStatus, SemidefiniteAndUnboundedIsNotCalledOptimal) {
  // min ½x₀² − x₁ with x₁ unbounded above: no minimiser. Proximal steps grow without end.
  QpProblem p(2, 0, 0);
  p.H(0, 0) = 1.0;
  p.g << 0.0, -1.0;
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(2, 0, 0).ok());
  Eigen::VectorXd x(2);
  SolveReport rep;
  const SolveStatus st = solver.solve(p, x, rep);
  EXPECT_EQ(st, SolveStatus::iteration_limit) << toString(st);
  EXPECT_GT(rep.stationarity, 0.0);
  // Bounded by a row: then it has a minimiser and is solved.
  p.ub(1) = 3.0;
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  EXPECT_NEAR(x(1), 3.0, 1e-12);
  EXPECT_NEAR(x(0), 0.0, 1e-12);
}

TEST(DenseQpTruthfulStatus, IndefiniteHessiansAreRefused) {
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(3, 0, 0).ok());
  Eigen::VectorXd x(3);
  SolveReport rep;
  QpProblem p(3, 0, 0);
  p.lb.setConstant(-1.0);
  p.ub.setConstant(1.0);
  // Negative Schur complement: [[1, 2], [2, 1]] has eigenvalue −1.
  p.H << 1, 0, 0, 2, 1, 0, 0, 0, 1;
  EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::non_convex);
  // A zero pivot whose column is not zero: [[0, 1], [1, 1]] has eigenvalue (1 − √5)/2 < 0.
  p.H << 1, 0, 0, 0, 0, 0, 0, 1, 1;
  EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::non_convex);
  // The semidefinite neighbour [[1,0,0],[0,0,0],[0,0,1]] is accepted and solved.
  p.H << 1, 0, 0, 0, 0, 0, 0, 0, 1;
  p.g << 0.0, 1.0, 0.0;
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  EXPECT_NEAR(x(1), -1.0, 1e-12);
}

TEST(DenseQpTruthfulStatus, UnmetOptimalityToleranceIsInaccurateWithResiduals) {
  // optimality_tol = 0 cannot be met in floating point on a problem with active rows: the check
  // fails, refinements run, and the solver says so instead of claiming optimal.
  std::mt19937 rng(5);
  int inaccurate = 0, exact = 0;
  for (int trial = 0; trial < 50; ++trial) {
    GeneratedQp gq = randomQp(rng, Family::generic);
    const QpProblem& p = gq.problem;
    Settings s;
    s.optimality_tol = 0.0;
    DenseQpSolver solver;
    EXPECT_TRUE(solver.configure(p.numVars(), p.numEq(), p.numIneq(), s).ok());
    Eigen::VectorXd x(p.numVars());
    SolveReport rep;
    const SolveStatus st = solver.solve(p, x, rep);
    if (st == SolveStatus::optimal) {  // possible only with residuals exactly zero
      EXPECT_EQ(rep.stationarity, 0.0);
      ++exact;
      continue;
    }
    ASSERT_EQ(st, SolveStatus::inaccurate) << toString(st);
    EXPECT_EQ(rep.refinements, 2);
    EXPECT_GT(std::string(rep.message).size(), 0u);
    EXPECT_GT(rep.stationarity + rep.primal_feasibility, 0.0);
    // The point itself is still good: the residuals are at rounding level.
    EXPECT_LE(rep.stationarity, 1e-8 * (1.0 + p.g.lpNorm<Eigen::Infinity>()) * 1e3);
    ++inaccurate;
  }
  EXPECT_GT(inaccurate, 40) << exact << " solved with exactly zero residuals";
}

TEST(DenseQpTruthfulStatus, UnprovenInfeasibilityIsNotClaimed) {
  // A dependency tolerance near 1 makes the solver see independent constraints as dependent, so
  // it builds "certificates" for feasible problems. The check must reject them.
  std::mt19937 rng(8);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    GeneratedQp gq = randomQp(rng, Family::generic);
    const QpProblem& p = gq.problem;
    Settings s;
    s.dependency_tol = 0.999;
    DenseQpSolver solver;
    EXPECT_TRUE(solver.configure(p.numVars(), p.numEq(), p.numIneq(), s).ok());
    Eigen::VectorXd x(p.numVars());
    SolveReport rep;
    const SolveStatus st = solver.solve(p, x, rep);
    EXPECT_NE(st, SolveStatus::infeasible) << "trial " << trial << " " << gq.what;
    if (st == SolveStatus::optimal) {
      const ScaledKkt kkt =
          scaledKkt(p, x, solver.dualEq(), solver.dualIneq(), solver.dualBounds());
      EXPECT_LE(kkt.worst(), 1e-8);
    }
    checked += st != SolveStatus::optimal;
  }
  EXPECT_GT(checked, 0);  // the false-dependency path was reached
}

TEST(DenseQpTruthfulStatus, InfeasibleProblemsStillComeWithACertificate) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    GeneratedQp gq = randomQp(rng, Family::infeasible);
    const QpProblem& p = gq.problem;
    DenseQpSolver solver;
    EXPECT_TRUE(solver.configure(p.numVars(), p.numEq(), p.numIneq()).ok());
    Eigen::VectorXd x(p.numVars());
    SolveReport rep;
    EXPECT_EQ(solver.solve(p, x, rep), SolveStatus::infeasible) << gq.what << " " << rep.message;
  }
}

}  // namespace
}  // namespace fictel::qp::testing
