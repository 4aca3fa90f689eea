#include <fictel/math/se3.h>

#include "latency_stats.h"

namespace fictel::bench {
namespace {

void BM_PoseError(benchmark::State& state) {
  const math::Pose a{Vec3(0.3, 0.1, 0.5), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitX()))};
  math::Pose b{Vec3(0.31, 0.1, 0.49), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitY()))};
  LatencyStats stats;
  for (auto _ : state) {
    Vec6 e;
    stats.add(timeUs([&] { e = math::poseError(a, b); }));
    benchmark::DoNotOptimize(e);
    b.p.x() += 1e-12;
  }
  stats.report(state);
}
BENCHMARK(BM_PoseError)->Name("math_pose_error");

}  // namespace
}  // namespace fictel::bench
