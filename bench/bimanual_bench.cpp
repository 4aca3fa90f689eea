// Two arms coordinated on one object (replica/bimanual_motion_adaptation.h): the QP alone on the
// problems the MA really builds, replayed in order with the MA's warm start — the one it solves,
// its equalities eliminated (qp_bimanual, goal median ≤ 25 µs), and the full 26-variable one
// (qp_bimanual_full) — and the whole two-arm MA tick (both models at q_a, both Jacobians, the
// elimination, the QP, the update). The object (0.2 kg) is squeezed first, then
// carried around a 4 cm circle turning ±0.3 rad, with 1 s out of every 4 s towards an unreachable
// point so the speed and joint-limit bounds bind part of the time. And the two-arm replica cycle
// (replica_cycle_2arm): both arms' models at the measured and the adapted states, the two-arm MA,
// the relative Cartesian controller and both ICs — goal p99 ≤ 60 µs and ≤ 2.4 × the one-arm cycle
// (replica_cycle_1arm, bench/replica_bench.cpp) of the same run.
#include <cmath>
#include <vector>

#include <fictel/config/gains.h>
#include <fictel/replica/bimanual_controller.h>
#include <fictel/replica/bimanual_motion_adaptation.h>
#include <fictel/replica/motion_adaptation_ik.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/mujoco_arm_mount.h>
#include <fictel/robot/panda_limits.h>

#include "latency_stats.h"
#include "must_succeed.h"

namespace fictel::bench {
namespace {

constexpr const char* kTwoPandas = FICTEL_SOURCE_DIR "/models/two_pandas.xml";
constexpr const char* kPanda = FICTEL_SOURCE_DIR "/models/panda.xml";
constexpr int kRecordedTicks = 1000;

math::Pose objectTarget(const math::Pose& start, double t) {
  math::Pose x = start;
  const double w = 2.0 * M_PI * 0.5;
  x.p += 0.04 * Vec3(std::cos(w * t) - 1.0, std::sin(w * t), 0.0);
  if (std::fmod(t, 4.0) > 3.0) x.p.z() += 0.5;
  x.q = Quat(Eigen::AngleAxisd(0.3 * std::sin(0.5 * w * t), Vec3::UnitZ()));
  return x;
}

// Two arms holding an object between hands that face each other across it at (0.5, 0, 0.4).
struct TwoArms {
  std::array<std::unique_ptr<robot::MujocoArmModel>, 2> model;
  std::array<std::unique_ptr<robot::ArmData>, 2> data;
  replica::ArmPair pair;
  replica::BimanualMotionAdaptation ma;
  math::Pose start;

  TwoArms() {
    const replica::BimanualParams params;
    std::array<JointVec, 2> q;
    const robot::MjModelPtr scene = robot::loadMjModel(kTwoPandas);
    for (int h = 0; h < 2; ++h) {
      // Each arm's own model, mounted as in the scene (robot/mujoco_arm_mount.h).
      model[h] = std::make_unique<robot::MujocoArmModel>(
          *robot::armModelAsMounted(kPanda, *scene, h == 0 ? "left_" : "right_"));
      data[h] = std::make_unique<robot::ArmData>(model[h]->makeData());
      pair.model[h] = model[h].get();
      pair.data[h] = data[h].get();
    }
    mustSucceed(replica::solveFacingHands(params.arm, {model[0].get(), model[1].get()},
                                          robot::panda::kHome, Vec3(0.5, 0.0, 0.4), 0.05, q));
    mustSucceed(ma.configure(params, pair));
    mustSucceed(ma.engage(pair, q[0], q[1], {0.2, Vec3(0.5, 0.0, 0.4)}));
    start = ma.output().object_pose;
    for (int k = 0; k < 300; ++k) ma.update(pair, start);  // the squeeze builds up
  }
};

// The QPs of kRecordedTicks consecutive ticks: the one the MA solves (its equalities eliminated)
// and the full one it was reduced from.
struct Recorded {
  std::vector<qp::QpProblem> reduced, full;
};
const Recorded& recordedProblems() {
  static const Recorded set = [] {
    TwoArms arms;
    Recorded s;
    s.reduced.reserve(kRecordedTicks);
    s.full.reserve(kRecordedTicks);
    for (int k = 0; k < kRecordedTicks; ++k) {
      arms.ma.update(arms.pair, objectTarget(arms.start, 1e-3 * 4 * k));
      s.reduced.push_back(arms.ma.reducedProblem());
      s.full.push_back(arms.ma.problem());
    }
    return s;
  }();
  return set;
}

void replay(benchmark::State& state, const std::vector<qp::QpProblem>& set) {
  qp::Settings settings;  // as the MA solves them
  settings.warm_start = true;
  settings.compute_kkt_residuals = false;
  qp::DenseQpSolver solver;
  const int n = set[0].numVars(), n_eq = set[0].numEq();
  mustSucceed(solver.configure(n, n_eq, set[0].numIneq(), settings));
  qp::QpProblem tick = set[0];
  Eigen::VectorXd x(n);
  qp::SolveReport rep;
  LatencyStats stats;
  std::size_t i = 0;
  long solves = 0, failures = 0, iterations = 0, active = 0;
  for (auto _ : state) {
    if (set[i].numIneq() != solver.numIneq()) {  // the MA changed basis: its other solver
      state.PauseTiming();
      mustSucceed(solver.configure(n, n_eq, set[i].numIneq(), settings));
      state.ResumeTiming();
    }
    if (i == 0) solver.resetWarmStart();  // the replay starts over: no stale active set
    tick = set[i];                        // in cache, as right after the MA built it
    stats.add(timeUs([&] { solver.solve(tick, x, rep); }));
    benchmark::DoNotOptimize(x.data());
    failures += rep.status != qp::SolveStatus::optimal;
    iterations += rep.iterations;
    active += rep.active_set_size - n_eq;
    ++solves;
    i = (i + 1) % set.size();
  }
  stats.report(state);
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["active_ineq"] = static_cast<double>(active) / static_cast<double>(solves);
  state.counters["failures"] = static_cast<double>(failures);
}

// What the MA solves each tick: 14 variables; 49 rows and 13 bounds in the closed-form basis, 62
// rows in the orthonormal one (goal median ≤ 25 µs).
void BM_QpBimanual(benchmark::State& state) {
  replay(state, recordedProblems().reduced);
}
BENCHMARK(BM_QpBimanual)->Name("qp_bimanual");

// The same ticks' QPs before the elimination: 26 variables, 12 equalities, 36 rows, 26 bounds.
void BM_QpBimanualFull(benchmark::State& state) {
  replay(state, recordedProblems().full);
}
BENCHMARK(BM_QpBimanualFull)->Name("qp_bimanual_full");

void BM_BimanualMaUpdate(benchmark::State& state) {
  TwoArms arms;
  LatencyStats stats;
  double t = 0.0;
  long failures = 0;
  for (auto _ : state) {
    t += 1e-3;
    const math::Pose target = objectTarget(arms.start, t);
    stats.add(timeUs([&] { arms.ma.update(arms.pair, target); }));
    benchmark::DoNotOptimize(arms.ma.output().arm[0].q_adapted);
    failures += arms.ma.output().status != replica::MotionAdaptationStatus::ok;
  }
  stats.report(state);
  state.counters["failures"] = static_cast<double>(failures);
}
BENCHMARK(BM_BimanualMaUpdate)->Name("ma_update_bimanual");

void BM_ReplicaCycle2Arm(benchmark::State& state) {
  TwoArms arms;  // for the grasp configuration of both arms
  const auto cfg = config::readArmController(
      config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
  replica::BimanualControllerParams params;
  params.arm = cfg.params;
  params.arm.ic.load.payload_mass = 1.0;  // as the one-arm cycle: the payload terms evaluated
  replica::BimanualController controller(*arms.model[0], *arms.model[1]);
  mustSucceed(controller.configure(params));
  std::array<robot::ArmState, 2> s;
  for (int h = 0; h < 2; ++h) s[h].q = arms.ma.output().arm[h].q_adapted;
  mustSucceed(controller.reset(s, cfg.initial_switches));
  replica::BimanualCommand cmd;
  for (auto& a : cmd.arm) a.switches = cfg.initial_switches;
  cmd.object = {0.2, arms.start.p};
  cmd.coordination = true;
  cmd.relative_cartesian = true;
  replica::BimanualControllerOutput out;
  LatencyStats stats;
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    cmd.object_d = objectTarget(arms.start, t);
    // The "measured" arms trail the adapted states, so every model sees a new q each tick.
    for (int h = 0; h < 2; ++h) {
      s[h].q = 0.9 * s[h].q + 0.1 * out.coordination.arm[h].q_adapted;
      s[h].qd = out.coordination.arm[h].qd_adapted;
    }
    if (t < 2e-3) {
      for (int h = 0; h < 2; ++h) s[h].q = arms.ma.output().arm[h].q_adapted;
    }
    stats.add(timeUs([&] { controller.update(s, cmd, out); }));
    benchmark::DoNotOptimize(out.arm[1].tau);
  }
  stats.report(state);
}
BENCHMARK(BM_ReplicaCycle2Arm)->Name("replica_cycle_2arm");

}  // namespace
}  // namespace fictel::bench
