// The FC per 1 kHz tick on all three axes: the admittance with its stiffness-scaled damping, the
// yield regression and the hold against the operator's command, on a contact whose force and
// tool position change every tick.
#include <cmath>

#include <fictel/replica/force_control.h>

#include "latency_stats.h"
#include "must_succeed.h"

namespace fictel::bench {
namespace {

void BM_ForceControlUpdate(benchmark::State& state) {
  replica::ForceControl fc;
  mustSucceed(fc.configure(replica::ForceControlParams{}, 1e-3));
  replica::ForceControlInput in;
  in.enabled = true;
  in.axes = 0x07;
  in.h_d_W.head<3>() << 2.0, -3.0, -12.0;
  LatencyStats stats;
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    const Vec3 offset = fc.output().offset_W;
    in.p_d_W = Vec3(0.5 + 0.01 * std::sin(3.0 * t), 0.0, 0.4);
    in.v_d_W = Vec3(0.03 * std::cos(3.0 * t), 0.0, 0.0);
    in.tool_W = 0.5 * (in.p_d_W + offset);
    in.h_e_W.head<3>() = -400.0 * offset;
    in.stiffness_W.setConstant(500.0 + 2e4 * std::abs(std::sin(t)));
    stats.add(timeUs([&] { fc.update(in); }));
    benchmark::DoNotOptimize(fc.output());
  }
  stats.report(state);
}
BENCHMARK(BM_ForceControlUpdate)->Name("force_control_update");

}  // namespace
}  // namespace fictel::bench
