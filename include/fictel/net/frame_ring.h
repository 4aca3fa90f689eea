// A single-producer single-consumer queue of datagrams between the 1 kHz loop and a transport's
// I/O thread: fixed capacity, fixed slot size, no allocation, no lock (one atomic index per side).
// When it is full the newest datagram is refused (the producer cannot take a slot the consumer
// may be reading); the caller counts it.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

namespace fictel::net {

template <std::size_t kSlots, std::size_t kSlotBytes>
class FrameRing {
  static_assert(kSlots >= 2 && (kSlots & (kSlots - 1)) == 0, "kSlots: a power of two");

 public:
  /// Producer: copies `bytes` with its stamp [s]. False when full or larger than a slot.
  bool push(std::span<const std::uint8_t> bytes, double stamp_s) {
    if (bytes.size() > kSlotBytes) return false;
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= kSlots) return false;
    Slot& s = slots_[head & (kSlots - 1)];
    std::memcpy(s.bytes.data(), bytes.data(), bytes.size());
    s.size = bytes.size();
    s.stamp_s = stamp_s;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer: moves the oldest datagram into `out`. False when empty. A datagram larger than
  /// `out` is consumed and reported with size 0 and `too_big` set.
  bool pop(std::span<std::uint8_t> out, std::size_t& size, double& stamp_s, bool& too_big) {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return false;
    const Slot& s = slots_[tail & (kSlots - 1)];
    too_big = s.size > out.size();
    size = too_big ? 0 : s.size;
    if (!too_big) std::memcpy(out.data(), s.bytes.data(), s.size);
    stamp_s = s.stamp_s;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  bool empty() const {
    return head_.load(std::memory_order_acquire) == tail_.load(std::memory_order_acquire);
  }
  /// The producer's count of pushed datagrams: the consumer may wait on it (std::atomic::wait).
  const std::atomic<std::uint64_t>& pushed() const { return head_; }
  std::atomic<std::uint64_t>& pushed() { return head_; }

 private:
  struct Slot {
    std::size_t size = 0;
    double stamp_s = 0.0;
    std::array<std::uint8_t, kSlotBytes> bytes{};
  };
  std::array<Slot, kSlots> slots_{};
  alignas(64) std::atomic<std::uint64_t> head_{0};  // written by the producer only
  alignas(64) std::atomic<std::uint64_t> tail_{0};  // written by the consumer only
};

}  // namespace fictel::net
