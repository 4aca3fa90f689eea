#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include <fictel/link/simulated_channel.h>

namespace fictel::link {
namespace {

// SplitMix64 finaliser: turns (seed, stream id) into well-separated engine seeds.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Bounds the rejection sampler; with bound ≥ 0.1σ the chance of exhausting it is < 1e-30.
constexpr int kMaxNormalTries = 1000;

}  // namespace

SimulatedChannel::SimulatedChannel() {
  const Status defaults = configure(SimulatedChannelParams{});
  (void)defaults;  // the defaults are valid (tested)
}

Status SimulatedChannel::configure(const SimulatedChannelParams& params) {
  if (std::string err = params.validate(); !err.empty()) return Status::invalid(std::move(err));
  params_ = params;
  capacity_ = params.effectiveCapacity();
  storage_.assign(capacity_ * params.max_datagram_bytes, 0);
  slots_.assign(capacity_, Slot{});
  free_.resize(capacity_);
  order_.assign(capacity_, 0);
  reset();
  return {};
}

Status SimulatedChannel::retune(const SimulatedChannelParams& params) {
  if (std::string err = params.validate(); !err.empty()) return Status::invalid(std::move(err));
  if (params.max_datagram_bytes != params_.max_datagram_bytes) {
    return Status::invalid("max_datagram_bytes cannot change online");
  }
  if ((params.duplicate_probability > 0.0) != (params_.duplicate_probability > 0.0)) {
    return Status::invalid("duplicate_probability cannot be switched on or off online");
  }
  SimulatedChannelParams need = params;
  need.capacity = 0;  // what the new delay needs, not what was asked for
  if (need.effectiveCapacity() > capacity_) {
    return Status::invalid("delay_s = " + std::to_string(params.maxDelay()) + " s needs " +
                           std::to_string(need.effectiveCapacity()) +
                           " datagrams in flight; the queue holds " + std::to_string(capacity_));
  }
  params_ = params;
  params_.capacity = capacity_;
  return {};
}

void SimulatedChannel::reset() {
  // Highest slot ids at the bottom so slots are handed out 0, 1, 2, ...
  free_.resize(capacity_);  // within the capacity reserved by configure(): no allocation
  for (std::size_t i = 0; i < capacity_; ++i) {
    free_[i] = static_cast<std::uint32_t>(capacity_ - 1 - i);
  }
  head_ = 0;
  count_ = 0;
  loss_rng_.seed(mixSeed(params_.seed, 0));
  jitter_rng_.seed(mixSeed(params_.seed, 1));
  duplicate_rng_.seed(mixSeed(params_.seed, 2));
  corrupt_rng_.seed(mixSeed(params_.seed, 3));
  counters_ = ChannelCounters{};
  next_send_index_ = 0;
  max_delivered_index_ = 0;
  delivered_any_ = false;
  last_accepted_send_s_ = 0.0;
  accepted_any_ = false;
  last_arrival_s_ = 0.0;
}

// 53 random bits → [0, 1). Written out (not std::uniform_real_distribution, whose algorithm is
// implementation-defined) so that runs replay identically across standard libraries.
double SimulatedChannel::drawUniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double SimulatedChannel::drawJitter() {
  const double b = params_.jitter_bound_s;
  switch (params_.jitter) {
    case JitterModel::kNone:
      return 0.0;
    case JitterModel::kUniform:
      return b * (2.0 * drawUniform01(jitter_rng_) - 1.0);
    case JitterModel::kTruncatedNormal:
      for (int i = 0; i < kMaxNormalTries; ++i) {
        // Box–Muller; 1 − u lies in (0, 1], so the log is finite.
        const double u1 = 1.0 - drawUniform01(jitter_rng_);
        const double u2 = drawUniform01(jitter_rng_);
        const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
        const double j = params_.jitter_stddev_s * z;
        if (std::abs(j) <= b) return j;
      }
      return 0.0;
  }
  return 0.0;
}

SendResult SimulatedChannel::send(std::span<const std::uint8_t> bytes, double now_s) {
  if (!std::isfinite(now_s)) return SendResult::kBadTime;
  if (bytes.size() > params_.max_datagram_bytes) {
    ++counters_.rejected_oversize;
    return SendResult::kOversize;
  }
  if (params_.max_rate_hz > 0.0 && accepted_any_ &&
      now_s - last_accepted_send_s_ < 1.0 / params_.max_rate_hz - kRateLimitTolerance_s) {
    ++counters_.dropped_rate_limit;
    return SendResult::kRateLimited;
  }
  accepted_any_ = true;
  last_accepted_send_s_ = now_s;
  ++counters_.sent;
  const std::uint64_t index = next_send_index_++;

  // Every decision is drawn for every datagram, so each stream advances the same way whatever
  // the other decisions were.
  const bool lost = drawUniform01(loss_rng_) < params_.loss_probability;
  const bool duplicate = drawUniform01(duplicate_rng_) < params_.duplicate_probability;
  const double jitter_first = drawJitter();
  const double jitter_second = drawJitter();
  if (lost) {
    ++counters_.lost;
    return SendResult::kQueued;
  }
  const double delay = params_.delayAt(now_s);
  const bool queued = enqueue(bytes, now_s + delay + jitter_first, index);
  if (duplicate) {
    ++counters_.duplicated;
    enqueue(bytes, now_s + delay + jitter_second, index);
  }
  return queued ? SendResult::kQueued : SendResult::kDroppedOverflow;
}

bool SimulatedChannel::enqueue(std::span<const std::uint8_t> bytes, double arrival_s,
                               std::uint64_t send_index) {
  // Corruption is drawn for every copy offered, dropped or not, to keep the stream aligned.
  const bool corrupt = drawUniform01(corrupt_rng_) < params_.corrupt_probability;
  const double bit_u = drawUniform01(corrupt_rng_);
  if (count_ == capacity_) {
    ++counters_.dropped_overflow;
    if (params_.overflow == OverflowPolicy::kDropNewest) return false;
    std::size_t oldest = 0;
    for (std::size_t k = 1; k < count_; ++k) {
      if (slots_[order_[ringIndex(k)]].send_index < slots_[order_[ringIndex(oldest)]].send_index) {
        oldest = k;
      }
    }
    removeAt(oldest);
  }
  if (!params_.allow_reordering) {
    arrival_s = std::max(arrival_s, last_arrival_s_);
    last_arrival_s_ = arrival_s;
  }

  const std::uint32_t id = free_.back();
  free_.pop_back();
  Slot& slot = slots_[id];
  slot.arrival_s = arrival_s;
  slot.send_index = send_index;
  slot.size = static_cast<std::uint32_t>(bytes.size());
  slot.corrupted = corrupt && !bytes.empty();
  std::uint8_t* data = storage_.data() + static_cast<std::size_t>(id) * params_.max_datagram_bytes;
  if (!bytes.empty()) std::memcpy(data, bytes.data(), bytes.size());
  if (slot.corrupted) {
    const auto bits = static_cast<double>(bytes.size() * 8);
    const auto bit = std::min(static_cast<std::size_t>(bit_u * bits), bytes.size() * 8 - 1);
    data[bit / 8] = static_cast<std::uint8_t>(data[bit / 8] ^ (1u << (bit % 8)));
  }

  // Insertion into the arrival-sorted ring: walk back from the tail past later arrivals. Equal
  // arrivals keep send order. With bounded jitter the walk is short.
  std::size_t k = count_;
  while (k > 0 && slots_[order_[ringIndex(k - 1)]].arrival_s > arrival_s) {
    order_[ringIndex(k)] = order_[ringIndex(k - 1)];
    --k;
  }
  order_[ringIndex(k)] = id;
  ++count_;
  return true;
}

void SimulatedChannel::removeAt(std::size_t k) {
  free_.push_back(order_[ringIndex(k)]);
  for (std::size_t i = k; i + 1 < count_; ++i) order_[ringIndex(i)] = order_[ringIndex(i + 1)];
  --count_;
}

bool SimulatedChannel::poll(double now_s, std::span<std::uint8_t> out, Delivery& delivery) {
  while (count_ > 0) {
    const std::uint32_t id = order_[head_];
    const Slot& slot = slots_[id];
    if (!(slot.arrival_s <= now_s)) return false;
    head_ = (head_ + 1) % capacity_;
    --count_;
    free_.push_back(id);
    if (slot.size > out.size()) {
      ++counters_.dropped_receive_buffer;
      continue;
    }
    const std::uint8_t* data =
        storage_.data() + static_cast<std::size_t>(id) * params_.max_datagram_bytes;
    if (slot.size > 0) std::memcpy(out.data(), data, slot.size);
    ++counters_.delivered;
    if (slot.corrupted) ++counters_.corrupted;
    if (delivered_any_ && slot.send_index < max_delivered_index_) ++counters_.reordered;
    max_delivered_index_ =
        delivered_any_ ? std::max(max_delivered_index_, slot.send_index) : slot.send_index;
    delivered_any_ = true;
    delivery.size = slot.size;
    delivery.arrival_time_s = slot.arrival_s;
    return true;
  }
  return false;
}

}  // namespace fictel::link
