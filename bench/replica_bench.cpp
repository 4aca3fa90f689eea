// One arm's replica cycle with motion adaptation: both model evaluations (MA at q_a, IC at the
// measured q), the MA's QP and the IC — everything the replica adds to a 1 kHz tick (goal
// p99 ≤ 40 µs) — and the MA alone. The target circles 5 cm around the start and a slow far
// excursion makes the speed and joint-limit bounds bind part of the time, so the QP sees both
// inactive and active constraint sets.
#include <cmath>

#include <fictel/config/gains.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

#include "latency_stats.h"
#include "must_succeed.h"

namespace fictel::bench {
namespace {

constexpr const char* kModel = FICTEL_SOURCE_DIR "/models/panda.xml";

// A moving target: a 5 cm circle at 0.5 Hz, plus a 0.6 m reach out every 4 s (unreachable in
// part, so the MA's bounds bind).
math::Pose movingTarget(const math::Pose& start, double t) {
  math::Pose x = start;
  const double w = 2.0 * M_PI * 0.5;
  x.p += 0.05 * Vec3(std::cos(w * t) - 1.0, std::sin(w * t), 0.0);
  const double reach = std::fmod(t, 4.0) < 1.0 ? 0.6 : 0.0;
  x.p.x() += reach;
  x.q =
      (Quat(Eigen::AngleAxisd(0.3 * std::sin(0.5 * w * t), Vec3::UnitZ())) * start.q).normalized();
  return x;
}

void BM_ReplicaCycle1Arm(benchmark::State& state) {
  const robot::MujocoArmModel model(kModel);
  const auto cfg = config::readInteraction(
      config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
  replica::ArmControllerParams params;
  params.ic = cfg.params;
  params.ic.load.payload_mass = 1.0;  // a declared tool: the payload terms are evaluated too
  replica::ArmController controller(model);
  mustSucceed(controller.configure(params));
  robot::ArmState s;
  s.q = robot::panda::kHome;
  mustSucceed(controller.reset(s, cfg.initial_switches));
  replica::ArmCommand cmd;
  cmd.switches = cfg.initial_switches;
  const math::Pose start = controller.startPose();
  replica::ArmControllerOutput out;
  LatencyStats stats;
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    cmd.x_d = movingTarget(start, t);
    // The "measured" arm trails the adapted state, so the IC model sees a new q every tick.
    s.q = 0.9 * s.q + 0.1 * out.ma.q_adapted;
    s.qd = out.ma.qd_adapted;
    if (t < 2e-3) s.q = robot::panda::kHome;
    stats.add(timeUs([&] { controller.update(s, cmd, out); }));
    benchmark::DoNotOptimize(out.tau);
  }
  stats.report(state);  // the MA's own cost: ma_update
}
BENCHMARK(BM_ReplicaCycle1Arm)->Name("replica_cycle_1arm");

void BM_MaUpdate(benchmark::State& state) {
  const robot::MujocoArmModel model(kModel);
  robot::ArmData data = model.makeData();
  replica::MotionAdaptation ma;
  mustSucceed(ma.configure(replica::MotionAdaptationParams{}, model.limits(), model));
  mustSucceed(ma.reset(model, data, robot::panda::kHome));
  const math::Pose start = ma.output().x_adapted;
  replica::LoadParams payload;
  payload.payload_mass = 1.0;
  LatencyStats stats;
  double t = 0.0;
  long ticks = 0, active = 0;
  for (auto _ : state) {
    t += 1e-3;
    const math::Pose target = movingTarget(start, t);
    stats.add(timeUs([&] { ma.update(model, data, target, &payload); }));
    benchmark::DoNotOptimize(ma.output().q_adapted);
    ++ticks;
    active += ma.output().active.any();
  }
  stats.report(state);
  state.counters["active_share"] =
      ticks > 0 ? static_cast<double>(active) / static_cast<double>(ticks) : 0.0;
}
BENCHMARK(BM_MaUpdate)->Name("ma_update");

}  // namespace
}  // namespace fictel::bench
