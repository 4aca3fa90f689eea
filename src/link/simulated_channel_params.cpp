#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <fictel/link/simulated_channel.h>

namespace fictel::link {
namespace {

// Guards configure() against parameters that would ask for an absurd queue.
constexpr std::size_t kMaxCapacity = 10'000'000;
constexpr std::size_t kMaxSlotBytes = 65'536;

std::string fail(const char* field, const char* requirement, double value) {
  std::ostringstream os;
  os << "SimulatedChannelParams." << field << " " << requirement << " (got " << value << ")";
  return os.str();
}

bool inUnit(double p) {
  return std::isfinite(p) && p >= 0.0 && p <= 1.0;
}

}  // namespace

double SimulatedChannelParams::delayAt(double t) const {
  if (delay_schedule_size > 0) {
    const auto n = static_cast<std::size_t>(delay_schedule_size);
    if (t <= delay_schedule[0].time_s) return delay_schedule[0].delay_s;
    for (std::size_t i = 1; i < n; ++i) {
      const DelayBreakpoint& a = delay_schedule[i - 1];
      const DelayBreakpoint& b = delay_schedule[i];
      if (t < b.time_s) {
        const double s = (t - a.time_s) / (b.time_s - a.time_s);
        return a.delay_s + s * (b.delay_s - a.delay_s);
      }
    }
    return delay_schedule[n - 1].delay_s;
  }
  if (delay_sine_amplitude_s == 0.0) return delay_s;
  return delay_s +
         delay_sine_amplitude_s * std::sin(2.0 * std::numbers::pi * t / delay_sine_period_s);
}

double SimulatedChannelParams::minDelay() const {
  if (delay_schedule_size > 0) {
    double m = delay_schedule[0].delay_s;
    for (int i = 1; i < delay_schedule_size; ++i) {
      m = std::min(m, delay_schedule[static_cast<std::size_t>(i)].delay_s);
    }
    return m;
  }
  return delay_s - delay_sine_amplitude_s;
}

double SimulatedChannelParams::maxDelay() const {
  if (delay_schedule_size > 0) {
    double m = delay_schedule[0].delay_s;
    for (int i = 1; i < delay_schedule_size; ++i) {
      m = std::max(m, delay_schedule[static_cast<std::size_t>(i)].delay_s);
    }
    return m;
  }
  return delay_s + delay_sine_amplitude_s;
}

std::size_t SimulatedChannelParams::effectiveCapacity() const {
  if (capacity > 0) return capacity;
  const double rate = max_rate_hz > 0.0 ? std::min(max_rate_hz, sender_rate_hz) : sender_rate_hz;
  const double bound = jitter == JitterModel::kNone ? 0.0 : jitter_bound_s;
  const double in_queue_s = maxDelay() + bound + receiver_poll_period_s;
  const double per_copy = std::ceil(in_queue_s * rate) + 1.0;
  const double copies = duplicate_probability > 0.0 ? 2.0 : 1.0;
  const double total = per_copy * copies;
  if (!std::isfinite(total) || total > static_cast<double>(kMaxCapacity)) return kMaxCapacity + 1;
  return static_cast<std::size_t>(total);
}

std::string SimulatedChannelParams::validate() const {
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!finite_nonneg(delay_s)) return fail("delay_s", "must be finite and >= 0", delay_s);
  if (!finite_nonneg(delay_sine_amplitude_s)) {
    return fail("delay_sine_amplitude_s", "must be finite and >= 0", delay_sine_amplitude_s);
  }
  if (delay_sine_amplitude_s > delay_s) {
    return fail("delay_sine_amplitude_s", "must not exceed delay_s (delay would go negative)",
                delay_sine_amplitude_s);
  }
  if (!(std::isfinite(delay_sine_period_s) && delay_sine_period_s > 0.0)) {
    return fail("delay_sine_period_s", "must be finite and > 0", delay_sine_period_s);
  }
  if (delay_schedule_size < 0 || delay_schedule_size > kMaxDelayBreakpoints) {
    return fail("delay_schedule_size", "must be in [0, 8]", delay_schedule_size);
  }
  for (int i = 0; i < delay_schedule_size; ++i) {
    const DelayBreakpoint& b = delay_schedule[static_cast<std::size_t>(i)];
    if (!std::isfinite(b.time_s))
      return fail("delay_schedule[].time_s", "must be finite", b.time_s);
    if (!finite_nonneg(b.delay_s)) {
      return fail("delay_schedule[].delay_s", "must be finite and >= 0", b.delay_s);
    }
    if (i > 0 && !(b.time_s > delay_schedule[static_cast<std::size_t>(i - 1)].time_s)) {
      return fail("delay_schedule[].time_s", "must be strictly increasing", b.time_s);
    }
  }
  if (jitter != JitterModel::kNone && jitter != JitterModel::kUniform &&
      jitter != JitterModel::kTruncatedNormal) {
    return fail("jitter", "must be kNone, kUniform or kTruncatedNormal",
                static_cast<double>(jitter));
  }
  if (jitter != JitterModel::kNone) {
    if (!finite_nonneg(jitter_bound_s)) {
      return fail("jitter_bound_s", "must be finite and >= 0", jitter_bound_s);
    }
    if (jitter_bound_s > minDelay()) {
      return fail("jitter_bound_s",
                  "must not exceed the smallest delay (a datagram would arrive before it was sent)",
                  jitter_bound_s);
    }
  }
  if (jitter == JitterModel::kTruncatedNormal) {
    if (!(std::isfinite(jitter_stddev_s) && jitter_stddev_s > 0.0)) {
      return fail("jitter_stddev_s", "must be finite and > 0", jitter_stddev_s);
    }
    if (!(jitter_bound_s > 0.0)) {
      return fail("jitter_bound_s", "must be > 0 for a truncated normal", jitter_bound_s);
    }
  }
  if (!inUnit(loss_probability)) {
    return fail("loss_probability", "must be in [0, 1]", loss_probability);
  }
  if (!inUnit(duplicate_probability)) {
    return fail("duplicate_probability", "must be in [0, 1]", duplicate_probability);
  }
  if (!inUnit(corrupt_probability)) {
    return fail("corrupt_probability", "must be in [0, 1]", corrupt_probability);
  }
  if (!finite_nonneg(max_rate_hz)) {
    return fail("max_rate_hz", "must be finite and >= 0 (0 = unlimited)", max_rate_hz);
  }
  if (!(std::isfinite(sender_rate_hz) && sender_rate_hz > 0.0)) {
    return fail("sender_rate_hz", "must be finite and > 0", sender_rate_hz);
  }
  if (!finite_nonneg(receiver_poll_period_s)) {
    return fail("receiver_poll_period_s", "must be finite and >= 0", receiver_poll_period_s);
  }
  if (max_datagram_bytes == 0 || max_datagram_bytes > kMaxSlotBytes) {
    return fail("max_datagram_bytes", "must be in [1, 65536]",
                static_cast<double>(max_datagram_bytes));
  }
  if (overflow != OverflowPolicy::kDropOldest && overflow != OverflowPolicy::kDropNewest) {
    return fail("overflow", "must be kDropOldest or kDropNewest", static_cast<double>(overflow));
  }
  const std::size_t cap = effectiveCapacity();
  if (cap > kMaxCapacity) {
    return fail(capacity > 0 ? "capacity" : "sender_rate_hz",
                "gives a queue longer than 10^7 datagrams (lower the delay or the rate, or set "
                "capacity)",
                static_cast<double>(cap));
  }
  return {};
}

}  // namespace fictel::link
