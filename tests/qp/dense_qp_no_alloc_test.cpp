// solve() must not touch the heap. Eigen allocates with std::malloc (not operator new), so this
// executable interposes the C allocator itself: every malloc/calloc/realloc/aligned allocation is
// counted while a solve runs (operator new ends up in malloc too), over all code paths (optimal,
// degenerate, infeasible, warm start, iteration limit, non-convex and invalid input).
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>

#include "random_qp.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
inline void countOne() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

// glibc's own entry points; defining malloc & co. in the executable interposes them process-wide.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t align, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  countOne();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  countOne();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  countOne();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t align, std::size_t size) {
  countOne();
  return __libc_memalign(align, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) {
  countOne();
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) {
  countOne();
  *out = __libc_memalign(align, size);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) {
  __libc_free(p);
}
}

namespace fictel::qp::testing {
namespace {

struct Counted {
  SolveStatus status;
  long allocations;
};

Counted countedSolve(DenseQpSolver& solver, const QpProblem& p, Eigen::VectorXd& x) {
  SolveReport rep;
  g_allocations = 0;
  g_counting = true;
  const SolveStatus status = solver.solve(p, x, rep);
  g_counting = false;
  return {status, g_allocations.load()};
}

TEST(DenseQpNoAlloc, CounterSeesAllocations) {
  // The counter itself works: operator new and an Eigen temporary inside the window are seen.
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
  const Eigen::MatrixXd m = Eigen::MatrixXd::Random(20, 20);
  g_allocations = 0;
  g_counting = true;
  const Eigen::MatrixXd product = m * m;  // Eigen's storage comes from std::malloc
  g_counting = false;
  EXPECT_GE(g_allocations.load(), 1);
  EXPECT_TRUE(std::isfinite(product.trace()));
}

TEST(DenseQpNoAlloc, SolveNeverAllocates) {
  int seen[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 600; ++i) {
    std::mt19937 rng(77 + i);
    const auto fam = static_cast<Family>(i % 3);
    GeneratedQp gq = randomQp(rng, fam);
    QpProblem& p = gq.problem;
    Settings s;
    s.warm_start = i % 2 == 0;
    if (i % 50 == 7) s.max_iterations = 2;
    DenseQpSolver solver;
    solver.configure(p.numVars(), p.numEq(), p.numIneq(), s);
    Eigen::VectorXd x(p.numVars());
    // Solve twice (second one warm when enabled) with a perturbed gradient in between.
    Counted c = countedSolve(solver, p, x);
    EXPECT_EQ(c.allocations, 0) << "problem " << i << " " << gq.what << " " << toString(c.status);
    ++seen[static_cast<int>(c.status)];
    p.g *= 1.01;
    c = countedSolve(solver, p, x);
    EXPECT_EQ(c.allocations, 0) << "problem " << i << " (second) " << toString(c.status);
    ++seen[static_cast<int>(c.status)];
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
  for (int k = 0; k < 5; ++k) {
    EXPECT_GT(seen[k], 0) << "status " << toString(static_cast<SolveStatus>(k)) << " never hit";
  }
}

}  // namespace
}  // namespace fictel::qp::testing
