// The 1 kHz costs of the robot model (what a controller pays per cycle) and of the simulated plant.
#include <cmath>

#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>
#include <fictel/sim/arm_plant.h>

#include "latency_stats.h"

namespace fictel::bench {
namespace {

const char* kPandaModel = FICTEL_SOURCE_DIR "/models/panda.xml";

void BM_ModelUpdate(benchmark::State& state) {
  const robot::MujocoArmModel model(kPandaModel);
  robot::ArmData data = model.makeData();
  const int flange = model.siteId("flange");
  JointVec q = robot::panda::kHome;
  const JointVec qd = JointVec::Constant(0.1);
  Jacobian jac;
  LatencyStats stats;
  double t = 0.0;
  for (auto _ : state) {
    q[0] = 0.5 * std::sin(t);  // a new configuration every call
    t += 1e-3;
    stats.add(timeUs([&] {
      model.compute(q, qd, data);
      data.siteJacobian(flange, jac);
      benchmark::DoNotOptimize(data.massMatrix().data());
      benchmark::DoNotOptimize(data.bias().data());
    }));
    benchmark::DoNotOptimize(jac.data());
  }
  stats.report(state);
}
BENCHMARK(BM_ModelUpdate)->Name("model_update");

void BM_PlantStep(benchmark::State& state) {
  sim::ArmPlant plant{sim::ArmPlantConfig{}};
  JointVec tau = JointVec::Zero();
  LatencyStats stats;
  int k = 0;
  const JointVec q_home = plant.state().q;
  const JointVec kp = (JointVec() << 20, 20, 20, 20, 5, 5, 5).finished();
  const JointVec kd = (JointVec() << 5, 5, 5, 5, 0.5, 0.5, 0.5).finished();
  for (auto _ : state) {
    // Joint 1 swings under a 2 Hz torque; a soft PD keeps every joint near home for long runs.
    const robot::ArmState& s = plant.state();
    tau = kp.cwiseProduct(q_home - s.q) - kd.cwiseProduct(s.qd);
    tau[0] += std::sin(4.0 * M_PI * 1e-3 * k++);
    bool ok = false;
    stats.add(timeUs([&] { ok = plant.step(tau); }));
    if (!ok) {
      state.SkipWithError(plant.fault().message().data());
      break;
    }
  }
  stats.report(state);
}
BENCHMARK(BM_PlantStep)->Name("plant_step");

}  // namespace
}  // namespace fictel::bench
