#include <cmath>

#include <fictel/fic/nlpd.h>

#include "latency_stats.h"

namespace fictel::bench {
namespace {

// One fic::Nlpd::update with the published replica gains, on an error that keeps moving so both
// springs pass through divergence and convergence.
void BM_NlpdUpdate(benchmark::State& state) {
  fic::NlpdParams params;
  params.linear = {100.0, 0.05, 0.06, 17.5};
  params.angular = {5.0, 0.6, 0.785, 20.0};
  params.damping_linear = 2.5;
  params.damping_angular = 1.25;
  fic::Nlpd nlpd;
  if (!nlpd.configure(params).ok()) {
    state.SkipWithError("bad NLPD parameters");
    return;
  }
  LatencyStats stats;
  double t = 0.0;
  for (auto _ : state) {
    const double c = std::cos(3.0 * t), s = std::sin(3.0 * t);
    Vec6 error, rate, twist;
    error << 0.07 * c, 0.02 * s, 0.01, 0.5 * s, 0.2 * c, 0.1;
    rate << -0.21 * s, 0.06 * c, 0.0, 1.5 * c, -0.6 * s, 0.0;
    twist = -rate;
    Vec6 wrench;
    stats.add(timeUs([&] { wrench = nlpd.update(error, rate, twist); }));
    benchmark::DoNotOptimize(wrench);
    t += 1e-3;
  }
  stats.report(state);
}
BENCHMARK(BM_NlpdUpdate)->Name("nlpd_update");

}  // namespace
}  // namespace fictel::bench
