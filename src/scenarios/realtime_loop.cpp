#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <sys/prctl.h>
#include <time.h>

#include <nlohmann/json.hpp>

#include <fictel/scenarios/realtime_loop.h>

namespace fictel::scenarios {

RealtimeLoop::RealtimeLoop(const net::NodeClock& clock, double period_s)
    : clock_(clock), period_s_(period_s) {
  // Linux wakes a sleeper up to its timer slack (50 µs by default) late: ask for 1 µs.
  prctl(PR_SET_TIMERSLACK, 1000UL, 0UL, 0UL, 0UL);
}

double RealtimeLoop::waitNext() {
  if (k_ == 0) start_s_ = clock_.now();
  const double scheduled = start_s_ + static_cast<double>(k_) * period_s_;
  // steady_clock is CLOCK_MONOTONIC: sleep to the absolute instant, so no drift accumulates.
  const auto wake = clock_.epoch + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>(scheduled));
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wake.time_since_epoch());
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns.count() / 1000000000);
  ts.tv_nsec = static_cast<long>(ns.count() % 1000000000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
  cycle_start_s_ = clock_.now();
  const double late = std::max(0.0, cycle_start_s_ - scheduled);
  max_lateness_s_ = std::max(max_lateness_s_, late);
  ++lateness_[std::min(kBins - 1, static_cast<std::size_t>(late / kBin_s))];
  ++k_;
  return scheduled;
}

void RealtimeLoop::endCycle() {
  const double end = clock_.now();
  const double work = std::max(0.0, end - cycle_start_s_);
  max_work_s_ = std::max(max_work_s_, work);
  ++work_[std::min(kBins - 1, static_cast<std::size_t>(work / kBin_s))];
  ++cycles_;
  if (end > start_s_ + static_cast<double>(k_) * period_s_) ++misses_;
}

double RealtimeLoop::quantile(const std::array<std::uint64_t, kBins>& h, std::uint64_t n,
                              double p) {
  if (n == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(n)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += h[i];
    if (seen >= std::max<std::uint64_t>(rank, 1)) return (static_cast<double>(i) + 1.0) * kBin_s;
  }
  return static_cast<double>(kBins) * kBin_s;
}

double RealtimeLoop::latenessQuantile(double p) const {
  return quantile(lateness_, k_, p);
}
double RealtimeLoop::workQuantile(double p) const {
  return quantile(work_, cycles_, p);
}

void RealtimeLoop::writeTo(nlohmann::json& s) const {
  // Quantiles are the upper edges of 10 µs bins.
  s["loop"] = {
      {"period_s", period_s_},
      {"cycles", cycles_},
      {"deadline_misses", misses_},
      {"period_jitter_us",
       {{"p50", 1e6 * latenessQuantile(0.5)},
        {"p99", 1e6 * latenessQuantile(0.99)},
        {"max", 1e6 * max_lateness_s_}}},
      {"cycle_work_us",
       {{"p50", 1e6 * workQuantile(0.5)},
        {"p99", 1e6 * workQuantile(0.99)},
        {"max", 1e6 * max_work_s_}}},
  };
}

}  // namespace fictel::scenarios
