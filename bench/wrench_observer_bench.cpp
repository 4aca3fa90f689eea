// The tool wrench estimate per 1 kHz tick: the momentum observer's update and the damped
// pseudo-inverse of Jᵀ at the ee site (a 6×6 LDLT), on a model already evaluated at the measured
// state (the replica reuses the IC's evaluation, so the model's cost is in model_update, not
// here). The arm sweeps a circle so that M, the bias and J change every tick.
#include <cmath>

#include <fictel/replica/tool_wrench_estimator.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

#include "latency_stats.h"
#include "must_succeed.h"

namespace fictel::bench {
namespace {

void BM_WrenchObserverUpdate(benchmark::State& state) {
  const robot::MujocoArmModel model(FICTEL_SOURCE_DIR "/models/panda.xml");
  robot::ArmData data = model.makeData();
  robot::ArmState s;
  s.q = robot::panda::kHome;
  model.compute(s.q, s.qd, data);
  s.tau_measured = data.gravity();
  replica::ToolWrenchEstimator est;
  mustSucceed(est.configure(replica::ToolWrenchParams{}, model, 1e-3));
  mustSucceed(est.reset(data, s));
  est.startTare();
  LatencyStats stats;
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    const double w = 2.0 * M_PI * 0.5;
    for (int i = 0; i < kArmDof; ++i) {
      s.q[i] = robot::panda::kHome[i] + 0.2 * std::sin(w * t + i);
      s.qd[i] = 0.2 * w * std::cos(w * t + i);
    }
    model.compute(s.q, s.qd, data);
    s.tau_measured = data.bias();
    s.tau_measured[1] += 2.0;  // an external torque to estimate
    stats.add(timeUs([&] { est.update(data, s); }));
    benchmark::DoNotOptimize(est.wrench());
  }
  stats.report(state);
}
BENCHMARK(BM_WrenchObserverUpdate)->Name("wrench_observer_update");

}  // namespace
}  // namespace fictel::bench
