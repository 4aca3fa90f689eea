// The newest value from one writer to one reader, neither ever waiting (a triple buffer): the
// 1 kHz loop publishes what the console shows; the web server's thread takes the newest when it
// sends a frame. Values the reader never took are overwritten: a slow reader sees fewer of them,
// never older ones, and the writer never waits for it.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace fictel::console {

template <class T>
class LatestSlot {
  static_assert(std::is_trivially_copyable_v<T>, "copied without allocation");

 public:
  /// Writer: publishes `v` (overwrites what the reader has not taken). Never blocks.
  void write(const T& v) {
    buffers_[back_] = v;
    const std::uint8_t old = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
    back_ = old & kIndex;
  }

  /// Reader: the newest value into `out`; false (and `out` untouched) when nothing new was written
  /// since the last take.
  bool take(T& out) {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    const std::uint8_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndex;
    out = buffers_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3, kFresh = 0x4;
  std::array<T, 3> buffers_{};
  std::atomic<std::uint8_t> middle_{1};
  std::uint8_t back_ = 0;   // the writer's
  std::uint8_t front_ = 2;  // the reader's
};

}  // namespace fictel::console
