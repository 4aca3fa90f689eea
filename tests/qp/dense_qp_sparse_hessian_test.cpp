// Hessians with zero blocks: the factorisation works inside H's envelope only (hessian_factor.cpp),
// so every pattern the envelope can take must give the same minimiser as a dense factorisation:
// block diagonal (the two-arm MA's), banded, arrowhead (a dense last row: the envelope is full),
// interleaved blocks (an envelope wider than the nonzeros) and a random sparse SPD pattern.
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>

#include "alglib_reference.h"
#include "kkt_check.h"
#include "random_qp.h"

namespace fictel::qp::testing {
namespace {

using Pattern = std::function<Eigen::MatrixXd(std::mt19937&, int)>;

// An SPD matrix with the nonzeros of `mask` (symmetric, diagonal set): a dominant diagonal keeps
// it definite whatever the off-diagonal values.
Eigen::MatrixXd spdOnMask(std::mt19937& rng, const Eigen::MatrixXi& mask) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(0.1, 10.0);
  const auto n = mask.rows();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j + 1; i < n; ++i) {
      if (mask(i, j) != 0) h(i, j) = h(j, i) = u(rng);
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    h(i, i) = h.row(i).cwiseAbs().sum() + scale(rng);
  }
  return h;
}

Eigen::MatrixXd blockDiagonal(std::mt19937& rng, int n) {
  Eigen::MatrixXi mask = Eigen::MatrixXi::Zero(n, n);
  std::uniform_int_distribution<int> size(1, std::max(1, n / 2));
  for (int start = 0; start < n;) {
    const int b = std::min(size(rng), n - start);
    mask.block(start, start, b, b).setOnes();
    start += b;
  }
  return spdOnMask(rng, mask);
}

Eigen::MatrixXd banded(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> width(0, 3);
  const int w = width(rng);
  Eigen::MatrixXi mask = Eigen::MatrixXi::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - w); j <= std::min(n - 1, i + w); ++j) mask(i, j) = 1;
  }
  return spdOnMask(rng, mask);
}

Eigen::MatrixXd arrowhead(std::mt19937& rng, int n) {
  Eigen::MatrixXi mask = Eigen::MatrixXi::Identity(n, n);
  mask.row(n - 1).setOnes();
  mask.col(n - 1).setOnes();
  return spdOnMask(rng, mask);
}

Eigen::MatrixXd interleaved(std::mt19937& rng, int n) {  // even and odd variables apart
  Eigen::MatrixXi mask = Eigen::MatrixXi::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) mask(i, j) = (i - j) % 2 == 0;
  }
  return spdOnMask(rng, mask);
}

Eigen::MatrixXd randomSparse(std::mt19937& rng, int n) {
  std::bernoulli_distribution keep(0.15);
  Eigen::MatrixXi mask = Eigen::MatrixXi::Identity(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) mask(i, j) = mask(j, i) = keep(rng);
  }
  return spdOnMask(rng, mask);
}

struct Named {
  const char* name;
  Pattern make;
};
const std::vector<Named>& patterns() {
  static const std::vector<Named> all = {{"block-diagonal", blockDiagonal},
                                         {"banded", banded},
                                         {"arrowhead", arrowhead},
                                         {"interleaved", interleaved},
                                         {"random-sparse", randomSparse}};
  return all;
}

TEST(DenseQpSparseHessian, UnconstrainedMinimiserIsMinusHInverseG) {
  DenseQpSolver solver;
  for (const Named& pat : patterns()) {
    for (int seed = 0; seed < 50; ++seed) {
      std::mt19937 rng(7000 + seed);
      const int n = 1 + seed % 20;
      QpProblem p;
      p.resize(n, 0, 0);
      p.H = pat.make(rng, n);
      std::normal_distribution<double> g(0.0, 1.0);
      for (int i = 0; i < n; ++i) p.g[i] = g(rng);
      ASSERT_TRUE(solver.configure(n, 0, 0).ok());
      Eigen::VectorXd x(n);
      SolveReport rep;
      ASSERT_EQ(solver.solve(p, x, rep), SolveStatus::optimal) << pat.name << " seed " << seed;
      const Eigen::VectorXd ref = -p.H.ldlt().solve(p.g);
      EXPECT_LE((x - ref).lpNorm<Eigen::Infinity>(), 1e-10 * (1.0 + ref.lpNorm<Eigen::Infinity>()))
          << pat.name << " n=" << n << " seed " << seed;
    }
  }
}

// The random feasible families with their Hessian replaced by a structured one: KKT holds and
// the objective is ALGLIB's; warm-started re-solves (the MA's use) agree with cold ones.
TEST(DenseQpSparseHessian, ConstrainedProblemsMeetKktAndAgreeWithAlglib) {
  DenseQpSolver cold, warm;
  Settings warm_settings;
  warm_settings.warm_start = true;
  int compared = 0;
  for (const Named& pat : patterns()) {
    for (int seed = 0; seed < 60; ++seed) {
      std::mt19937 rng(9000 + seed);
      GeneratedQp gq =
          randomQp(rng, seed % 3 == 0 ? Family::degenerate : Family::generic, 2, 24, 48);
      QpProblem& p = gq.problem;
      p.H = pat.make(rng, p.numVars());
      const std::string ctx = std::string(pat.name) + " seed " + std::to_string(seed) + " (" +
                              gq.what + ", n=" + std::to_string(p.numVars()) + ")";
      ASSERT_TRUE(cold.configure(p.numVars(), p.numEq(), p.numIneq()).ok());
      ASSERT_TRUE(warm.configure(p.numVars(), p.numEq(), p.numIneq(), warm_settings).ok());
      Eigen::VectorXd x(p.numVars()), xw(p.numVars());
      SolveReport rep, rep_w;
      ASSERT_EQ(cold.solve(p, x, rep), SolveStatus::optimal) << ctx << " " << rep.message;
      const ScaledKkt kkt = scaledKkt(p, x, cold.dualEq(), cold.dualIneq(), cold.dualBounds());
      EXPECT_LE(kkt.worst(), 1e-8) << ctx;
      const AlglibResult ref = solveWithAlglib(p, AlglibAlgo::dense_ipm);
      ASSERT_GT(ref.termination_type, 0) << ctx;
      EXPECT_LE(std::abs(rep.objective - ref.objective) / (1.0 + std::abs(ref.objective)), 1e-6)
          << ctx;
      ++compared;
      // Warm: the same problem, then its gradient nudged, as consecutive MA ticks.
      ASSERT_EQ(warm.solve(p, xw, rep_w), SolveStatus::optimal) << ctx;
      std::normal_distribution<double> nudge(0.0, 1e-2);
      for (Eigen::Index i = 0; i < p.g.size(); ++i) p.g[i] += nudge(rng);
      ASSERT_EQ(cold.solve(p, x, rep), SolveStatus::optimal) << ctx;
      ASSERT_EQ(warm.solve(p, xw, rep_w), SolveStatus::optimal) << ctx;
      EXPECT_LE((x - xw).lpNorm<Eigen::Infinity>(), 1e-7 * (1.0 + x.lpNorm<Eigen::Infinity>()))
          << ctx;
    }
  }
  EXPECT_EQ(compared, 5 * 60);
}

}  // namespace
}  // namespace fictel::qp::testing
