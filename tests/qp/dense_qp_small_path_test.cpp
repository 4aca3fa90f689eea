// The small-problem path (n ≤ 6, solved cold) against the general path on the same problems: the
// same statuses, the same minimiser (H is definite, so it is unique), KKT residuals checked
// independently (kkt_check.h), and every case it must leave to the general path left there.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>

#include "kkt_check.h"
#include "random_qp.h"

namespace fictel::qp::testing {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

struct Solved {
  SolveStatus status;
  SolveReport report;
  Eigen::VectorXd x, y_eq, y_in, y_bd;
};

Solved solveWith(const QpProblem& p, bool small_path, Settings s = {}) {
  s.small_problem_path = small_path;
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(p.numVars(), p.numEq(), p.numIneq(), s).ok());
  Solved out;
  out.x = Eigen::VectorXd::Zero(p.numVars());
  out.status = solver.solve(p, out.x, out.report);
  out.y_eq = solver.dualEq();
  out.y_in = solver.dualIneq();
  out.y_bd = solver.dualBounds();
  return out;
}

// A small problem with a known answer: min ½‖x − c‖² over 0 ≤ x, x₀ + x₁ ≤ 1.
QpProblem boxedProjection() {
  QpProblem p(2, 0, 1);
  p.H.setIdentity();
  p.g << -2.0, -1.0;  // c = (2, 1)
  p.C << 1.0, 1.0;
  p.l << -std::numeric_limits<double>::infinity();
  p.u << 1.0;
  p.lb.setZero();
  return p;
}

TEST(DenseQpSmallPath, SolvesAKnownProblemOnThePath) {
  const Solved s = solveWith(boxedProjection(), true);
  ASSERT_EQ(s.status, SolveStatus::optimal);
  EXPECT_TRUE(s.report.small_problem_path);
  // The projection of (2, 1) onto {x ≥ 0, x₀ + x₁ ≤ 1}: (1, 0), with multiplier 1 on the row and
  // 0 on x₁ ≥ 0 (degenerate: x₁'s bound is active with a zero multiplier, or inactive).
  EXPECT_NEAR(s.x(0), 1.0, 1e-15);
  EXPECT_NEAR(s.x(1), 0.0, 1e-15);
  EXPECT_NEAR(s.y_in(0), 1.0, 1e-14);
  EXPECT_NEAR(s.report.objective, 0.5 * (1.0 + 1.0) - 2.5, 1e-14);  // ½‖x − c‖² − ½‖c‖²
  const Solved general = solveWith(boxedProjection(), false);
  ASSERT_EQ(general.status, SolveStatus::optimal);
  EXPECT_FALSE(general.report.small_problem_path);
  EXPECT_NEAR((s.x - general.x).lpNorm<Eigen::Infinity>(), 0.0, 1e-15);
}

TEST(DenseQpSmallPath, AgreesWithTheGeneralPathOnRandomProblems) {
  constexpr int kProblems = 20000;
  int on_path = 0, optimal = 0, infeasible = 0, generic_off_path = 0;
  double worst_kkt = 0.0, worst_dx = 0.0, worst_obj = 0.0;
  for (int i = 0; i < kProblems; ++i) {
    std::mt19937 rng(4242 + i);
    const int k = i % 20;  // 60 % generic, 25 % degenerate, 15 % infeasible
    const Family fam =
        k < 12 ? Family::generic : (k < 17 ? Family::degenerate : Family::infeasible);
    const GeneratedQp gq = randomQp(rng, fam, 1, 6, 12);
    const QpProblem& p = gq.problem;
    const std::string ctx =
        "problem " + std::to_string(i) + " (" + gq.what + ", n=" + std::to_string(p.numVars()) +
        ", me=" + std::to_string(p.numEq()) + ", mi=" + std::to_string(p.numIneq()) + ")";
    const Solved fast = solveWith(p, true);
    const Solved general = solveWith(p, false);
    ASSERT_EQ(fast.status, general.status) << ctx;
    ASSERT_FALSE(general.report.small_problem_path) << ctx;
    if (fast.report.small_problem_path) {
      ++on_path;
      ASSERT_EQ(fast.status, SolveStatus::optimal) << ctx << ": the path only claims optimal";
    } else if (fam == Family::generic && p.numIneq() < 8 * p.numVars()) {
      // Nothing in a generic problem needs the general path's remedies (many rows per variable
      // keep the general path's bounds-first selection).
      ++generic_off_path;
    }
    if (fast.status == SolveStatus::infeasible) {
      ++infeasible;
      EXPECT_GT(certificateRadius(p, fast.y_eq, fast.y_in, fast.y_bd), 1e6) << ctx;
      continue;
    }
    ASSERT_EQ(fast.status, SolveStatus::optimal) << ctx;
    ++optimal;
    const double kkt = scaledKkt(p, fast.x, fast.y_eq, fast.y_in, fast.y_bd).worst();
    worst_kkt = std::max(worst_kkt, kkt);
    EXPECT_LE(kkt, 1e-9) << ctx;
    const double scale = 1.0 + general.x.lpNorm<Eigen::Infinity>();
    const double dx = (fast.x - general.x).lpNorm<Eigen::Infinity>() / scale;
    worst_dx = std::max(worst_dx, dx);
    EXPECT_LE(dx, 1e-9) << ctx;
    const double dobj = std::abs(fast.report.objective - general.report.objective) /
                        (1.0 + std::abs(general.report.objective));
    worst_obj = std::max(worst_obj, dobj);
    EXPECT_LE(dobj, 1e-9) << ctx;
    // The report describes the returned point as the general path's describes its own (the two
    // points differ by rounding; a residual is a rounding-level number, so absolute tolerances).
    EXPECT_NEAR(fast.report.stationarity, general.report.stationarity, 1e-9) << ctx;
    EXPECT_NEAR(fast.report.primal_feasibility, general.report.primal_feasibility, 1e-9) << ctx;
    EXPECT_NEAR(fast.report.complementarity, general.report.complementarity, 1e-9) << ctx;
    EXPECT_EQ(fast.report.dual_feasibility, 0.0) << ctx;
    EXPECT_EQ(fast.report.active_set_size > 0, general.report.active_set_size > 0) << ctx;
  }
  std::printf(
      "[small path] %d problems: %d optimal (%d on the small path), %d infeasible; worst "
      "scaled KKT %.2e, |dx| %.2e, |dobj| %.2e\n",
      kProblems, optimal, on_path, infeasible, worst_kkt, worst_dx, worst_obj);
  EXPECT_EQ(generic_off_path, 0);
  EXPECT_GT(on_path, optimal * 9 / 10);
}

TEST(DenseQpSmallPath, LeavesWhatItCannotClaimToTheGeneralPath) {
  // Infeasible: 1 ≤ x₀ + x₁ and x₀ + x₁ ≤ 0 on two rows.
  QpProblem inf(2, 0, 2);
  inf.H.setIdentity();
  inf.C << 1.0, 1.0, 1.0, 1.0;
  inf.l << 1.0, -std::numeric_limits<double>::infinity();
  inf.u << std::numeric_limits<double>::infinity(), 0.0;
  Solved s = solveWith(inf, true);
  EXPECT_EQ(s.status, SolveStatus::infeasible);
  EXPECT_FALSE(s.report.small_problem_path);
  EXPECT_GT(certificateRadius(inf, s.y_eq, s.y_in, s.y_bd), 1e6);

  // Semidefinite H: the proximal iterations of the general path.
  QpProblem psd = boxedProjection();
  psd.H(1, 1) = 0.0;
  s = solveWith(psd, true);
  EXPECT_EQ(s.status, SolveStatus::optimal);
  EXPECT_FALSE(s.report.small_problem_path);
  EXPECT_GT(s.report.proximal_iterations, 0);

  // Indefinite H and NaN input: the general path's status and message naming the field.
  QpProblem bad = boxedProjection();
  bad.H(0, 0) = -1.0;
  s = solveWith(bad, true);
  EXPECT_EQ(s.status, SolveStatus::non_convex);
  bad = boxedProjection();
  bad.C(0, 1) = kNan;
  s = solveWith(bad, true);
  EXPECT_EQ(s.status, SolveStatus::invalid_input);
  EXPECT_STREQ(s.report.message, "C is not finite");
  bad = boxedProjection();
  bad.u(0) = kNan;
  s = solveWith(bad, true);
  EXPECT_EQ(s.status, SolveStatus::invalid_input);
  EXPECT_STREQ(s.report.message, "l or u is NaN");

  // The iteration cap: the general path's iteration_limit with its counts.
  Settings capped;
  capped.max_iterations = 1;
  s = solveWith(boxedProjection(), true, capped);
  const Solved g = solveWith(boxedProjection(), false, capped);
  EXPECT_EQ(s.status, g.status);
  EXPECT_EQ(s.report.iterations, g.report.iterations);

  // Warm start: the general path (it keeps the active set between solves).
  Settings warm;
  warm.warm_start = true;
  s = solveWith(boxedProjection(), true, warm);
  EXPECT_EQ(s.status, SolveStatus::optimal);
  EXPECT_FALSE(s.report.small_problem_path);

  // An unreachable optimality tolerance: the path's check fails, the general path refines and
  // reports inaccurate.
  Settings exact;
  exact.optimality_tol = 0.0;
  QpProblem skew = boxedProjection();
  skew.H << 3.0, 0.0, 1.0, 7.0;  // lower triangle read
  skew.g << -0.3, -1.7;
  s = solveWith(skew, true, exact);
  const Solved ge = solveWith(skew, false, exact);
  EXPECT_EQ(s.status, ge.status);
  EXPECT_FALSE(s.report.small_problem_path && s.status != SolveStatus::optimal);
}

TEST(DenseQpSmallPath, ReportsSidesLikeTheGeneralPath) {
  // The active set is what rowSide()/boundSide() read after the solve.
  DenseQpSolver solver;
  ASSERT_TRUE(solver.configure(2, 0, 1).ok());
  const QpProblem p = boxedProjection();
  Eigen::VectorXd x(2);
  SolveReport rep;
  ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal);
  ASSERT_TRUE(rep.small_problem_path);
  EXPECT_EQ(solver.rowSide(0), -1);  // on its upper side
  EXPECT_EQ(rep.active_set_size, 1 + (solver.boundSide(1) != 0 ? 1 : 0));
  EXPECT_EQ(solver.boundSide(0), 0);
}

}  // namespace
}  // namespace fictel::qp::testing
