// solve() must not touch the heap: every global operator new of this executable is counted while
// a solve runs, over all code paths (optimal, degenerate, infeasible, warm start, iteration limit,
// non-convex and invalid input).
#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>

#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>

#include "random_qp.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* countedAlloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* countedAlignedAlloc(std::size_t size, std::align_val_t align) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  const auto a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) {
  return countedAlloc(size);
}
void* operator new[](std::size_t size) {
  return countedAlloc(size);
}
void* operator new(std::size_t size, std::align_val_t a) {
  return countedAlignedAlloc(size, a);
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return countedAlignedAlloc(size, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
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
  // The counter itself works: a vector allocation inside the window is seen.
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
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
