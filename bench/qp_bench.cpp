// Latency of the dense QP solver on SEIKO-like retargeting problems (Rouxel et al., TMECH 2022):
// one QP per 1 kHz tick, 14 variables (a bimanual-ish Δq), 6 equalities (closure-like), and 58
// inequality constraints = 14 two-sided variable bounds (joint position/velocity step limits) +
// 14 two-sided torque-limit rows + 30 one-sided rows (contact/cone-like). ALGLIB's dense QP
// solves the same seeded set as the reference.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <fictel/qp/dense_qp_solver.h>

#include "latency_stats.h"

#ifdef FICTEL_HAVE_ALGLIB
#include <optimization.h>
#endif

namespace fictel::bench {
namespace {

constexpr int kVars = 14, kEq = 6, kTorqueRows = 14, kConeRows = 30;
constexpr int kIneq = kTorqueRows + kConeRows;  // + 14 bounds = 58 inequality constraints
constexpr int kProblems = 2000;
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd gaussian(std::mt19937& rng, int r, int c, double sigma) {
  std::normal_distribution<double> nd(0.0, sigma);
  return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return nd(rng); });
}

// One tick of a SEIKO-like problem: weighted least-squares cost H = JᵀWJ + w_p·I + λI,
// g = −JᵀW·e − w_p·Δq*; closure equalities G·Δq = e_c; step bounds; torque rows
// |τ₀ + T·Δq| ≤ τ_max; cone-like rows cᵀΔq ≥ −margin.
qp::QpProblem seikoLikeProblem(std::mt19937& rng) {
  std::uniform_real_distribution<double> ud(0.0, 1.0);
  qp::QpProblem p(kVars, kEq, kIneq);
  const Eigen::MatrixXd jac = gaussian(rng, 6, kVars, 0.5);
  Eigen::VectorXd w(6);
  w << 1000, 1000, 1000, 100, 100, 100;
  const Eigen::VectorXd e_task = gaussian(rng, 6, 1, 0.01);  // clamped pose error [m, rad]
  const Eigen::VectorXd dq_post = gaussian(rng, kVars, 1, 0.1).cwiseMax(-0.1).cwiseMin(0.1);
  const double w_post = 2.5, lambda = 10.0;  // posture weight, 1e4·dt step regularisation
  p.H = jac.transpose() * w.asDiagonal() * jac;
  p.H.diagonal().array() += w_post + lambda;
  p.g = -jac.transpose() * w.asDiagonal() * e_task - w_post * dq_post;
  // A feasible step x_f well inside the limits anchors the equalities and the rows.
  const double step_limit = 0.004;  // dt·q̇_max [rad]
  const Eigen::VectorXd x_f = gaussian(rng, kVars, 1, 0.2 * step_limit);
  p.A = gaussian(rng, kEq, kVars, 0.5);
  p.b = p.A * x_f;
  for (int k = 0; k < kVars; ++k) {  // joint-limit fraction or velocity limit, whichever is nearer
    p.lb(k) = std::min(-step_limit * (0.3 + 0.7 * ud(rng)), x_f(k) - 1e-4);
    p.ub(k) = std::max(step_limit * (0.3 + 0.7 * ud(rng)), x_f(k) + 1e-4);
  }
  const Eigen::MatrixXd torque = gaussian(rng, kTorqueRows, kVars, 200.0);  // [Nm/rad]
  for (int j = 0; j < kTorqueRows; ++j) {
    const double tau_max = 10.0, tau0 = (2.0 * ud(rng) - 1.0) * 0.95 * tau_max;
    p.C.row(j) = torque.row(j);
    const double v = torque.row(j).dot(x_f);
    p.l(j) = std::min(-tau_max - tau0, v - 1e-3);
    p.u(j) = std::max(tau_max - tau0, v + 1e-3);
  }
  const Eigen::MatrixXd cone = gaussian(rng, kConeRows, kVars, 1.0);
  for (int j = 0; j < kConeRows; ++j) {
    p.C.row(kTorqueRows + j) = cone.row(j);
    p.l(kTorqueRows + j) = cone.row(j).dot(x_f) - 0.03 * ud(rng);
    p.u(kTorqueRows + j) = kInf;
  }
  return p;
}

const std::vector<qp::QpProblem>& problemSet() {
  static const std::vector<qp::QpProblem> set = [] {
    std::mt19937 rng(2024);
    std::vector<qp::QpProblem> s;
    s.reserve(kProblems);
    for (int i = 0; i < kProblems; ++i) s.push_back(seikoLikeProblem(rng));
    return s;
  }();
  return set;
}

void BM_QpOurs(benchmark::State& state) {
  const auto& set = problemSet();
  qp::DenseQpSolver solver;
  solver.configure(kVars, kEq, kIneq);
  Eigen::VectorXd x(kVars);
  qp::SolveReport rep;
  LatencyStats stats;
  std::size_t i = 0;
  long active = 0, solves = 0, failures = 0;
  for (auto _ : state) {
    const qp::QpProblem& p = set[i];
    stats.add(timeUs([&] { solver.solve(p, x, rep); }));
    benchmark::DoNotOptimize(x.data());
    failures += rep.status != qp::SolveStatus::optimal;
    active += rep.active_set_size - kEq;
    ++solves;
    i = (i + 1) % set.size();
  }
  stats.report(state);
  state.counters["active_ineq"] = static_cast<double>(active) / static_cast<double>(solves);
  state.counters["failures"] = static_cast<double>(failures);
}
BENCHMARK(BM_QpOurs)->Name("qp_ours");

}  // namespace
}  // namespace fictel::bench
