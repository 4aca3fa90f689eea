// Little-endian readers and writers over a fixed span. Every access is bounds-checked; a failed
// access sets a sticky error flag instead of touching memory outside the span.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

namespace fictel::link::wire {

static_assert(std::numeric_limits<double>::is_iec559, "the wire format carries IEEE-754 doubles");

class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}

  void u8(std::uint8_t v) { put(v, 1); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void f64(double v) { put(std::bit_cast<std::uint64_t>(v), 8); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void zeros(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) u8(0);
  }
  template <std::size_t N>
  void f64s(const std::array<double, N>& a) {
    for (const double v : a) f64(v);
  }

  bool ok() const { return ok_; }
  std::size_t position() const { return pos_; }

 private:
  void put(std::uint64_t v, std::size_t n) {
    if (!ok_ || out_.size() - pos_ < n) {
      ok_ = false;
      return;
    }
    for (std::size_t i = 0; i < n; ++i) out_[pos_ + i] = static_cast<std::uint8_t>(v >> (8 * i));
    pos_ += n;
  }

  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() { return get(8); }
  double f64() { return std::bit_cast<double>(get(8)); }
  template <std::size_t N>
  void f64s(std::array<double, N>& a) {
    for (double& v : a) v = f64();
  }

  bool ok() const { return ok_; }
  std::size_t position() const { return pos_; }

 private:
  std::uint64_t get(std::size_t n) {
    if (!ok_ || in_.size() - pos_ < n) {
      ok_ = false;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(in_[pos_ + i]) << (8 * i);
    pos_ += n;
    return v;
  }

  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace fictel::link::wire
