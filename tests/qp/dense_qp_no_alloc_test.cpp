// solve() must not touch the heap: tests/support/alloc_counter.h counts operator new and the C
// allocator (Eigen allocates with std::malloc) while a solve runs, over all code paths (optimal,
// degenerate, infeasible, warm start, iteration limit, semidefinite H (proximal iterations),
// inaccurate, non-convex and invalid input), on the general and the small-problem path.
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>

#include "alloc_counter.h"
#include "random_qp.h"

namespace fictel::qp::testing {
namespace {

struct Counted {
  SolveStatus status;
  long allocations;
};

Counted countedSolve(DenseQpSolver& solver, const QpProblem& p, Eigen::VectorXd& x) {
  SolveReport rep;
  const fictel::testing::AllocationGuard guard;
  const SolveStatus status = solver.solve(p, x, rep);
  return {status, static_cast<long>(guard.count())};
}

TEST(DenseQpNoAlloc, CounterSeesAllocations) {
  // The counter itself works: operator new and an Eigen temporary inside the window are seen.
  std::size_t by_new = 0, by_eigen = 0;
  {
    const fictel::testing::AllocationGuard guard;
    auto* v = new std::vector<double>(100);
    by_new = guard.count();
    delete v;
  }
  EXPECT_GE(by_new, 2u);
  const Eigen::MatrixXd m = Eigen::MatrixXd::Random(20, 20);
  Eigen::MatrixXd product;
  {
    const fictel::testing::AllocationGuard guard;
    product = m * m;  // Eigen's storage comes from std::malloc
    by_eigen = guard.count();
  }
  EXPECT_GE(by_eigen, 1u);
  EXPECT_TRUE(std::isfinite(product.trace()));
}

TEST(DenseQpNoAlloc, SolveNeverAllocates) {
  int seen[kNumSolveStatuses] = {};
  for (int i = 0; i < 600; ++i) {
    std::mt19937 rng(77 + i);
    const auto fam = static_cast<Family>(i % 3);
    // Every fourth problem small and solved cold: the small-problem path (and its fallbacks).
    GeneratedQp gq = i % 4 == 1 ? randomQp(rng, fam, 1, 6, 12) : randomQp(rng, fam);
    QpProblem& p = gq.problem;
    Settings s;
    s.warm_start = i % 2 == 0;
    if (i % 50 == 7) s.max_iterations = 2;
    DenseQpSolver solver;
    EXPECT_TRUE(solver.configure(p.numVars(), p.numEq(), p.numIneq(), s).ok());
    Eigen::VectorXd x(p.numVars());
    // Solve twice (second one warm when enabled) with a perturbed gradient in between.
    Counted c = countedSolve(solver, p, x);
    EXPECT_EQ(c.allocations, 0) << "problem " << i << " " << gq.what << " " << toString(c.status);
    ++seen[static_cast<int>(c.status)];
    p.g *= 1.01;
    c = countedSolve(solver, p, x);
    EXPECT_EQ(c.allocations, 0) << "problem " << i << " (second) " << toString(c.status);
    ++seen[static_cast<int>(c.status)];
    if (i % 10 == 5) {  // semidefinite H (a zeroed row and column): the proximal path
      QpProblem psd = p;
      psd.H.row(0).setZero();
      psd.H.col(0).setZero();
      c = countedSolve(solver, psd, x);
      EXPECT_EQ(c.allocations, 0) << "problem " << i << " (semidefinite) " << toString(c.status);
      ++seen[static_cast<int>(c.status)];
    }
    if (i % 20 == 9) {  // an unreachable optimality tolerance: refinements, then inaccurate
      Settings exact = s;
      exact.optimality_tol = 0.0;
      DenseQpSolver strict;
      EXPECT_TRUE(strict.configure(p.numVars(), p.numEq(), p.numIneq(), exact).ok());
      c = countedSolve(strict, p, x);
      EXPECT_EQ(c.allocations, 0) << "problem " << i << " (strict) " << toString(c.status);
      ++seen[static_cast<int>(c.status)];
    }
    if (i % 40 == 3) {  // non-convex and invalid input paths
      p.H(0, 0) = -1.0;
      c = countedSolve(solver, p, x);
      EXPECT_EQ(c.status, SolveStatus::non_convex);
      EXPECT_EQ(c.allocations, 0);
      ++seen[static_cast<int>(c.status)];
      p.H(0, 0) = std::numeric_limits<double>::quiet_NaN();
      c = countedSolve(solver, p, x);
      EXPECT_EQ(c.status, SolveStatus::invalid_input);
      EXPECT_EQ(c.allocations, 0);
      ++seen[static_cast<int>(c.status)];
    }
  }
  for (int k = 0; k < kNumSolveStatuses; ++k) {
    EXPECT_GT(seen[k], 0) << "status " << toString(static_cast<SolveStatus>(k)) << " never hit";
  }
}

}  // namespace
}  // namespace fictel::qp::testing
