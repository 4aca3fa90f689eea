// One arm's replica cycle with motion adaptation: both model evaluations (MA at q_a, IC at the
// measured q), the MA's QP and the IC — everything the replica adds to a 1 kHz tick (goal
// p99 ≤ 40 µs) — and the MA alone. The target circles 5 cm around the start and a slow far
// excursion makes the speed and joint-limit bounds bind part of the time, so the QP sees both
// inactive and active constraint sets.
#include <cmath>
#include <vector>

#include <fictel/config/gains.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/replica/tracking_margin.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

#include "latency_stats.h"
#include "must_succeed.h"
#include "one_arm_replica.h"

namespace fictel::bench {
namespace {

constexpr const char* kModel = FICTEL_SOURCE_DIR "/models/panda.xml";

void BM_ReplicaCycle1Arm(benchmark::State& state) {
  OneArmReplica replica;
  LatencyStats stats;
  for (auto _ : state) {
    replica.tick([&](auto&& update) { stats.add(timeUs(update)); });
    benchmark::DoNotOptimize(replica.output().tau);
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

// The singularity cue's cost (replica/tracking_margin.h): the MA's weighted 6×6 eigenproblem at
// the control site, at postures along a 10 s sweep of joint 6 towards the wrist singularity.
void BM_TrackingMargin(benchmark::State& state) {
  const robot::MujocoArmModel model(kModel);
  robot::ArmData data = model.makeData();
  const int site = model.siteId("ee");
  const replica::MotionAdaptationParams ma;
  std::vector<Jacobian> jacobians;
  for (int k = 0; k < 64; ++k) {
    JointVec q = robot::panda::kHome;
    q[5] = 1.8 * (1.0 - k / 63.0);
    model.compute(q, JointVec::Zero(), data);
    data.siteJacobian(site, jacobians.emplace_back());
  }
  LatencyStats stats;
  std::size_t k = 0;
  for (auto _ : state) {
    replica::TrackingMargin m;
    stats.add(timeUs([&] { m = replica::trackingMargin(jacobians[k++ % jacobians.size()], ma); }));
    benchmark::DoNotOptimize(m.gain);
  }
  stats.report(state);
}
BENCHMARK(BM_TrackingMargin)->Name("tracking_margin");

}  // namespace
}  // namespace fictel::bench
