// Property tests on 10 000 seeded random QPs (7–40 variables, up to 100 rows plus bounds):
// generic, degenerate and infeasible-by-construction families. KKT conditions are checked on all
// of them, and every objective (or infeasibility verdict) against ALGLIB.
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>

#include "alglib_reference.h"
#include "kkt_check.h"
#include "random_qp.h"

namespace fictel::qp::testing {
namespace {

constexpr int kProblems = 10000;
constexpr int kAlglibEvery = 1;  // every problem is also solved by ALGLIB
constexpr double kKktTol = 1e-8;
constexpr double kObjectiveRelTol = 1e-6;

Family familyOf(int i) {
  const int k = (i / kAlglibEvery) % 20;  // 60 % generic, 25 % degenerate, 15 % infeasible
  if (k < 12) return Family::generic;
  return k < 17 ? Family::degenerate : Family::infeasible;
}

struct Stats {
  int optimal = 0, infeasible = 0, alglib_compared = 0, alglib_infeasible_agree = 0;
  double worst_kkt = 0.0, worst_obj = 0.0, worst_x_known = 0.0;
  double min_cert_radius = std::numeric_limits<double>::infinity();
  long iterations = 0;
  int max_iterations = 0;
};

TEST(DenseQpRandom, KktAndAlglibOnTenThousandProblems) {
  Stats st;
  DenseQpSolver solver;
  for (int i = 0; i < kProblems; ++i) {
    std::mt19937 rng(1000 + i);
    const Family fam = familyOf(i);
    const GeneratedQp gq = randomQp(rng, fam);
    const QpProblem& p = gq.problem;
    EXPECT_TRUE(solver.configure(p.numVars(), p.numEq(), p.numIneq()).ok());
    Eigen::VectorXd x(p.numVars());
    SolveReport rep;
    const SolveStatus status = solver.solve(p, x, rep);
    const std::string ctx =
        "problem " + std::to_string(i) + " (" + gq.what + ", n=" + std::to_string(p.numVars()) +
        ", me=" + std::to_string(p.numEq()) + ", mi=" + std::to_string(p.numIneq()) + ")";
    st.iterations += rep.iterations;
    st.max_iterations = std::max(st.max_iterations, rep.iterations);
    if (fam == Family::infeasible) {
      ASSERT_EQ(status, SolveStatus::infeasible) << ctx;
      ++st.infeasible;
      const double radius =
          certificateRadius(p, solver.dualEq(), solver.dualIneq(), solver.dualBounds());
      st.min_cert_radius = std::min(st.min_cert_radius, radius);
      EXPECT_GT(radius, 1e6) << ctx;
    } else {
      ASSERT_EQ(status, SolveStatus::optimal)
          << ctx << " got " << toString(status) << " " << rep.message;
      ++st.optimal;
      const ScaledKkt kkt =
          scaledKkt(p, x, solver.dualEq(), solver.dualIneq(), solver.dualBounds());
      st.worst_kkt = std::max(st.worst_kkt, kkt.worst());
      EXPECT_LE(kkt.worst(), kKktTol)
          << ctx << " stat " << kkt.stationarity << " primal " << kkt.primal << " dual " << kkt.dual
          << " comp " << kkt.complementarity;
      // The report carries the same residuals, unscaled.
      EXPECT_NEAR(rep.objective, p.objective(x), 1e-12 * (1.0 + std::abs(rep.objective)));
      EXPECT_LE(rep.primal_feasibility, kKktTol * primalScale(p, x)) << ctx;
      if (gq.x_optimal.size()) {
        const double err = (x - gq.x_optimal).lpNorm<Eigen::Infinity>() /
                           (1.0 + gq.x_optimal.lpNorm<Eigen::Infinity>());
        st.worst_x_known = std::max(st.worst_x_known, err);
        EXPECT_LE(err, 1e-6) << ctx;
      }
    }
    if (i % kAlglibEvery != 0) continue;
    const AlglibResult ref = solveWithAlglib(p, AlglibAlgo::dense_ipm);
    if (fam == Family::infeasible) {
      // ALGLIB agrees when it reports failure (−2/−3) or stops (code 7, "best point so far") at a
      // point that violates the constraints (by more than 1e-7 scaled: its interior-point iterates
      // stop near 2e-7 on the most nearly consistent of our infeasible constructions, and the
      // Farkas certificate checked above is the independent proof).
      const Eigen::VectorXd none_eq = Eigen::VectorXd::Zero(p.numEq());
      const Eigen::VectorXd none_in = Eigen::VectorXd::Zero(p.numIneq());
      const Eigen::VectorXd none_bd = Eigen::VectorXd::Zero(p.numVars());
      const double ref_violation = scaledKkt(p, ref.x, none_eq, none_in, none_bd).primal;
      const bool agrees = ref.termination_type < 0 || ref_violation > 1e-7;
      if (agrees) ++st.alglib_infeasible_agree;
      EXPECT_TRUE(agrees) << ctx << " ALGLIB code " << ref.termination_type << " violation "
                          << ref_violation;
    } else {
      ASSERT_GT(ref.termination_type, 0) << ctx;
      const double rel = std::abs(rep.objective - ref.objective) / (1.0 + std::abs(ref.objective));
      st.worst_obj = std::max(st.worst_obj, rel);
      ++st.alglib_compared;
      EXPECT_LE(rel, kObjectiveRelTol)
          << ctx << " ours " << rep.objective << " alglib " << ref.objective;
    }
  }
  std::printf(
      "[qp] %d problems: %d optimal, %d infeasible; worst scaled KKT %.3g; worst |x - x*| %.3g;\n"
      "[qp] ALGLIB: %d objectives compared, worst rel diff %.3g; %d infeasible agreed; min "
      "certificate radius %.3g; iterations mean %.2f max %d\n",
      kProblems, st.optimal, st.infeasible, st.worst_kkt, st.worst_x_known, st.alglib_compared,
      st.worst_obj, st.alglib_infeasible_agree, st.min_cert_radius,
      static_cast<double>(st.iterations) / kProblems, st.max_iterations);
}

// Warm start on the random families: solve a problem, perturb its gradient, solve again warm from
// the first active set; status and objective must match a cold solve, KKT must still hold.
TEST(DenseQpRandom, WarmStartAgreesWithColdOnRandomFamilies) {
  std::normal_distribution<double> nd(0.0, 1.0);
  int compared = 0, warm_iterations = 0, cold_iterations = 0;
  double worst_obj = 0.0, worst_kkt = 0.0;
  for (int i = 0; i < 3000; ++i) {
    std::mt19937 rng(500000 + i);
    GeneratedQp gq = randomQp(rng, static_cast<Family>(i % 3));
    QpProblem& p = gq.problem;
    Settings ws;
    ws.warm_start = true;
    DenseQpSolver warm, cold;
    EXPECT_TRUE(warm.configure(p.numVars(), p.numEq(), p.numIneq(), ws).ok());
    EXPECT_TRUE(cold.configure(p.numVars(), p.numEq(), p.numIneq()).ok());
    Eigen::VectorXd xw(p.numVars()), xc(p.numVars());
    SolveReport rw, rc;
    warm.solve(p, xw, rw);
    for (int k = 0; k < p.numVars(); ++k) p.g(k) *= 1.0 + 0.01 * nd(rng);
    const SolveStatus sw = warm.solve(p, xw, rw);
    const SolveStatus sc = cold.solve(p, xc, rc);
    ASSERT_EQ(sw, sc) << "problem " << i << " " << gq.what;
    if (sc != SolveStatus::optimal) continue;
    ++compared;
    warm_iterations += rw.iterations;
    cold_iterations += rc.iterations;
    const double rel = std::abs(rw.objective - rc.objective) / (1.0 + std::abs(rc.objective));
    worst_obj = std::max(worst_obj, rel);
    EXPECT_LE(rel, 1e-9) << "problem " << i << " " << gq.what;
    const ScaledKkt kkt = scaledKkt(p, xw, warm.dualEq(), warm.dualIneq(), warm.dualBounds());
    worst_kkt = std::max(worst_kkt, kkt.worst());
    EXPECT_LE(kkt.worst(), kKktTol) << "problem " << i << " " << gq.what;
  }
  std::printf(
      "[qp] warm vs cold on %d perturbed random problems: worst rel objective diff %.3g, "
      "worst scaled KKT %.3g, iterations warm %d vs cold %d\n",
      compared, worst_obj, worst_kkt, warm_iterations, cold_iterations);
  EXPECT_LT(warm_iterations, cold_iterations);
}

}  // namespace
}  // namespace fictel::qp::testing
