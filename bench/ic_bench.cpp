// One interaction-controller cycle for one arm, model evaluation included: what the replica adds
// to every 1 kHz tick before MA.
#include <fictel/config/gains.h>
#include <fictel/replica/interaction_controller.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

#include "latency_stats.h"
#include "must_succeed.h"

namespace fictel::bench {
namespace {

void BM_IcUpdate1Arm(benchmark::State& state) {
  const robot::MujocoArmModel model(FICTEL_SOURCE_DIR "/models/panda.xml");
  robot::ArmData data = model.makeData();
  const auto cfg = config::readInteraction(
      config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
  replica::InteractionController ic;
  mustSucceed(ic.configure(cfg.params, model));
  robot::ArmState s;
  s.q = robot::panda::kHome;
  model.compute(s.q, s.qd, data);
  mustSucceed(ic.reset(s, data, cfg.initial_switches));
  replica::InteractionInput in;
  in.x_d = data.sitePose(ic.controlSite());
  in.x_d.p.x() += 0.02;
  in.q_ref = s.q;
  in.switches = cfg.initial_switches;
  replica::InteractionOutput out;
  LatencyStats stats;
  double phase = 0.0;
  for (auto _ : state) {
    // A slowly moving state so every cycle evaluates a new configuration.
    phase += 1e-3;
    s.q[0] = 0.1 * std::sin(phase);
    s.qd[0] = 0.1 * std::cos(phase);
    stats.add(timeUs([&] {
      model.compute(s.q, s.qd, data);
      ic.update(s, data, in, out);
    }));
    benchmark::DoNotOptimize(out.tau);
  }
  stats.report(state);
}
BENCHMARK(BM_IcUpdate1Arm)->Name("ic_update_1arm");

}  // namespace
}  // namespace fictel::bench
