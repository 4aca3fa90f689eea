// Latency of the dense QP solver on SEIKO-like retargeting problems (Rouxel et al., TMECH 2022):
// one QP per 1 kHz tick, 14 variables (a bimanual-ish Δq), 6 equalities (closure-like), and 58
// inequality constraints = 14 two-sided variable bounds (joint position/velocity step limits) +
// 14 two-sided torque-limit rows + 30 one-sided rows (contact/cone-like). ALGLIB's dense QP
// solves the same seeded set as the reference.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <fictel/qp/dense_qp_solver.h>

#include "latency_stats.h"

#ifdef FICTEL_HAVE_ALGLIB
#include <optimization.h>
#endif
#ifdef __linux__
#include <sys/resource.h>

#include "must_succeed.h"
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

// A 1 kHz controller builds its QP right before solving it, so the data is in cache: each tick's
// problem is copied into the working buffer outside the timed region (for both solvers).
void copyInto(const qp::QpProblem& src, qp::QpProblem& dst) {
  dst.H = src.H;
  dst.g = src.g;
  dst.A = src.A;
  dst.b = src.b;
  dst.C = src.C;
  dst.l = src.l;
  dst.u = src.u;
  dst.lb = src.lb;
  dst.ub = src.ub;
}

// The raw max of a run on a shared machine is set by preemption. The slowest problem of the set
// is found by timing every problem on each pass and keeping its fastest pass: the largest of
// these per-problem times is the algorithm's worst case ("worst_problem_us").
class PerProblemBest {
 public:
  explicit PerProblemBest(std::size_t n) : best_(n, kInf) {}
  void add(std::size_t i, double us) { best_[i] = std::min(best_[i], us); }
  double worst() const {
    double w = 0.0;
    for (double b : best_) w = std::isfinite(b) ? std::max(w, b) : w;
    return w;
  }

 private:
  std::vector<double> best_;
};

// Involuntary context switches of this thread so far (Linux; 0 elsewhere). Read outside the timed
// region to tell samples that were preempted by other processes from the solver's own tail.
long involuntarySwitches() {
#ifdef __linux__
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_nivcsw;
#else
  return 0;
#endif
}

void BM_QpOurs(benchmark::State& state) {
  const auto& set = problemSet();
  PerProblemBest per_problem(set.size());
  qp::DenseQpSolver solver;
  mustSucceed(solver.configure(kVars, kEq, kIneq));
  qp::QpProblem tick(kVars, kEq, kIneq);
  Eigen::VectorXd x(kVars);
  qp::SolveReport rep;
  LatencyStats stats;
  std::size_t i = 0;
  long active = 0, solves = 0, failures = 0, iterations = 0, preempted = 0;
  double max_unpreempted = 0.0;
  for (auto _ : state) {
    copyInto(set[i], tick);
    const long switches = involuntarySwitches();
    const double us = timeUs([&] { solver.solve(tick, x, rep); });
    if (involuntarySwitches() == switches) {
      max_unpreempted = std::max(max_unpreempted, us);
    } else {
      ++preempted;
    }
    stats.add(us);
    per_problem.add(i, us);
    benchmark::DoNotOptimize(x.data());
    failures += rep.status != qp::SolveStatus::optimal;
    active += rep.active_set_size - kEq;
    iterations += rep.iterations;
    ++solves;
    i = (i + 1) % set.size();
  }
  stats.report(state);
  state.counters["active_ineq"] = static_cast<double>(active) / static_cast<double>(solves);
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["worst_problem_us"] = per_problem.worst();
  state.counters["max_us_unpreempted"] = max_unpreempted;
  state.counters["preempted_samples"] = static_cast<double>(preempted);
}
BENCHMARK(BM_QpOurs)->Name("qp_ours");

// The same arm drifting slowly over consecutive ticks, solved with the warm start: the set's
// problem k plus a small, smooth perturbation of g and b (sub-millimetre target motion).
void BM_QpOursWarm(benchmark::State& state) {
  const auto& set = problemSet();
  qp::Settings settings;
  settings.warm_start = true;
  qp::DenseQpSolver solver;
  mustSucceed(solver.configure(kVars, kEq, kIneq, settings));
  qp::QpProblem tick(kVars, kEq, kIneq);
  Eigen::VectorXd x(kVars);
  qp::SolveReport rep;
  LatencyStats stats;
  long solves = 0, failures = 0, iterations = 0;
  constexpr int kTicksPerProblem = 100;
  for (auto _ : state) {
    const auto k = static_cast<std::size_t>(solves / kTicksPerProblem) % set.size();
    const double phase = 0.05 * static_cast<double>(solves % kTicksPerProblem);
    copyInto(set[k], tick);
    tick.g.array() *= 1.0 + 0.02 * std::sin(phase);
    tick.b.array() += 1e-5 * std::cos(phase);
    stats.add(timeUs([&] { solver.solve(tick, x, rep); }));
    benchmark::DoNotOptimize(x.data());
    failures += rep.status != qp::SolveStatus::optimal;
    iterations += rep.iterations;
    ++solves;
  }
  stats.report(state);
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["failures"] = static_cast<double>(failures);
}
BENCHMARK(BM_QpOursWarm)->Name("qp_ours_warm");

// Small problems (2–6 variables: a Cartesian or joint sub-problem, a force allocation): seeded
// random definite H, box bounds, a few two-sided rows, the unconstrained minimum outside the box
// for about half of them. A solve takes 0.1–0.3 µs, close to the clock's own cost, so each sample
// times a batch of consecutive problems and reports the mean per solve. `qp_small` takes the
// small-problem path (docs/qp.md), `qp_small_general` the general path on the same problems.
constexpr int kSmallProblems = 1024, kSmallBatch = 64;

const std::vector<qp::QpProblem>& smallProblemSet() {
  static const std::vector<qp::QpProblem> set = [] {
    std::mt19937 rng(2026);
    std::uniform_int_distribution<int> vars(2, 6);
    std::uniform_real_distribution<double> side(0.2, 1.0);
    std::vector<qp::QpProblem> s;
    s.reserve(kSmallProblems);
    for (int k = 0; k < kSmallProblems; ++k) {
      const int n = vars(rng), rows = n / 2;
      qp::QpProblem p(n, 0, rows);
      const Eigen::MatrixXd m = gaussian(rng, n, n, 1.0);
      p.H = m.transpose() * m / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
      p.g = gaussian(rng, n, 1, 1.0);
      p.C = gaussian(rng, rows, n, 1.0);
      for (int j = 0; j < rows; ++j) {
        p.l(j) = -side(rng);
        p.u(j) = side(rng);
      }
      for (int i = 0; i < n; ++i) {
        p.lb(i) = -side(rng);
        p.ub(i) = side(rng);
      }
      s.push_back(std::move(p));
    }
    return s;
  }();
  return set;
}

void runSmall(benchmark::State& state, bool small_path) {
  const auto& set = smallProblemSet();
  std::array<qp::DenseQpSolver, 5> solvers;  // one per n = 2..6, configured once
  qp::Settings settings;
  settings.small_problem_path = small_path;
  for (int n = 2; n <= 6; ++n) mustSucceed(solvers[n - 2].configure(n, 0, n / 2, settings));
  Eigen::VectorXd xs[5];
  for (int n = 2; n <= 6; ++n) xs[n - 2].resize(n);
  qp::SolveReport rep;
  LatencyStats stats;
  std::size_t i = 0;
  long solves = 0, failures = 0, on_path = 0;
  for (auto _ : state) {
    const std::size_t first = i;
    const double us = timeUs([&] {
      for (int b = 0; b < kSmallBatch; ++b) {
        const qp::QpProblem& p = set[(first + b) % set.size()];
        const int k = p.numVars() - 2;
        failures += solvers[k].solve(p, xs[k], rep) != qp::SolveStatus::optimal;
        on_path += rep.small_problem_path;
      }
    });
    stats.add(us / kSmallBatch);
    benchmark::DoNotOptimize(xs[0].data());
    i = (first + kSmallBatch) % set.size();
    solves += kSmallBatch;
  }
  stats.report(state);
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["small_path_share"] = static_cast<double>(on_path) / static_cast<double>(solves);
}
void BM_QpSmall(benchmark::State& state) {
  runSmall(state, true);
}
void BM_QpSmallGeneral(benchmark::State& state) {
  runSmall(state, false);
}
BENCHMARK(BM_QpSmall)->Name("qp_small");
BENCHMARK(BM_QpSmallGeneral)->Name("qp_small_general");

#ifdef FICTEL_HAVE_ALGLIB
// ALGLIB's dense QP (DENSE-IPM: on this set it is faster than BLEIC and as accurate) with its
// data copied from the tick's problem inside the timed region, as a user of it would have to.
struct AlglibQp {
  alglib::real_2d_array h, a;
  alglib::real_1d_array g, bl, bu, al, au, scale, x;
  AlglibQp() {
    h.setlength(kVars, kVars);
    a.setlength(kEq + kIneq, kVars);
    for (auto* v : {&g, &bl, &bu, &scale, &x}) v->setlength(kVars);
    al.setlength(kEq + kIneq);
    au.setlength(kEq + kIneq);
    for (int i = 0; i < kVars; ++i) scale[i] = 1.0;
  }
  static double side(double v) {
    return std::isfinite(v) ? v : (v > 0 ? alglib::fp_posinf : alglib::fp_neginf);
  }
  int solve(const qp::QpProblem& p, bool ipm) {
    for (int i = 0; i < kVars; ++i) {
      for (int j = 0; j < kVars; ++j) h[i][j] = i >= j ? p.H(i, j) : p.H(j, i);
      g[i] = p.g(i);
      bl[i] = side(p.lb(i));
      bu[i] = side(p.ub(i));
    }
    for (int r = 0; r < kEq; ++r) {
      for (int j = 0; j < kVars; ++j) a[r][j] = p.A(r, j);
      al[r] = au[r] = p.b(r);
    }
    for (int r = 0; r < kIneq; ++r) {
      for (int j = 0; j < kVars; ++j) a[kEq + r][j] = p.C(r, j);
      al[kEq + r] = side(p.l(r));
      au[kEq + r] = side(p.u(r));
    }
    alglib::minqpstate state;
    alglib::minqpreport rep;
    alglib::minqpcreate(kVars, state);
    alglib::minqpsetquadraticterm(state, h, false);
    alglib::minqpsetlinearterm(state, g);
    alglib::minqpsetbc(state, bl, bu);
    alglib::minqpsetlc2dense(state, a, al, au, kEq + kIneq);
    alglib::minqpsetscale(state, scale);
    if (ipm) {
      alglib::minqpsetalgodenseipm(state, 1e-10);
    } else {
      alglib::minqpsetalgobleic(state, 0.0, 0.0, 1e-10, 0);
    }
    alglib::minqpoptimize(state);
    alglib::minqpresults(state, x, rep);
    return static_cast<int>(rep.terminationtype);
  }
};

void runAlglib(benchmark::State& state, bool ipm) {
  const auto& set = problemSet();
  PerProblemBest per_problem(set.size());
  AlglibQp solver;
  qp::DenseQpSolver ours;  // only to check that both agree on the answer
  mustSucceed(ours.configure(kVars, kEq, kIneq));
  qp::QpProblem tick(kVars, kEq, kIneq);
  Eigen::VectorXd x_ours(kVars), x_ref(kVars);
  qp::SolveReport rep;
  LatencyStats stats;
  std::size_t i = 0;
  long failures = 0, solves = 0;
  double worst_rel = 0.0;
  for (auto _ : state) {
    copyInto(set[i], tick);
    int code = 0;
    const double us = timeUs([&] { code = solver.solve(tick, ipm); });
    stats.add(us);
    per_problem.add(i, us);
    failures += code <= 0;
    if (solves < static_cast<long>(set.size())) {
      state.PauseTiming();
      for (int k = 0; k < kVars; ++k) x_ref(k) = solver.x[k];
      ours.solve(tick, x_ours, rep);
      const double rel =
          std::abs(tick.objective(x_ref) - rep.objective) / (1.0 + std::abs(rep.objective));
      worst_rel = std::max(worst_rel, rel);
      state.ResumeTiming();
    }
    ++solves;
    i = (i + 1) % set.size();
  }
  stats.report(state);
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["worst_rel_obj_vs_ours"] = worst_rel;
  state.counters["worst_problem_us"] = per_problem.worst();
}
void BM_QpAlglib(benchmark::State& state) {
  runAlglib(state, true);
}
void BM_QpAlglibBleic(benchmark::State& state) {
  runAlglib(state, false);
}
BENCHMARK(BM_QpAlglib)->Name("qp_alglib");
BENCHMARK(BM_QpAlglibBleic)->Name("qp_alglib_bleic");
#endif

}  // namespace
}  // namespace fictel::bench
