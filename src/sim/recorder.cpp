#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include <fictel/sim/recorder.h>

namespace fictel::sim {
namespace {

// The longest "%.9g" of a double ("-1.23456789e-308") and its separator.
constexpr std::size_t kMaxValueChars = 17;

}  // namespace

void Recorder::Stream::open(const std::string& path, std::size_t capacity,
                            const std::string& header) {
  buffer.assign(std::max(capacity, header.size()), '\0');
  file = std::fopen(path.c_str(), "wb");
  if (!file) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  // Unbuffered: every flush is one write of the queued rows, nothing waits in stdio.
  std::setvbuf(file, nullptr, _IONBF, 0);
  write(header.data(), header.size());
}

void Recorder::Stream::write(const char* data, std::size_t n) {
  // One call on an unbuffered stream: glibc hands the whole block to write(2) (and repeats only
  // for the rest of a short write).
  if (std::fwrite(data, 1, n, file) != n) failed = true;
}

void Recorder::Stream::flush() {
  if (!file || used == 0) return;
  write(buffer.data(), used);
  used = 0;
}

bool Recorder::Stream::close() {
  if (!file) return true;
  flush();
  const bool closed = std::fclose(file) == 0;
  file = nullptr;
  return closed && !failed;
}

Recorder::Recorder(std::vector<std::string> columns, const std::string& path, Options options)
    : columns_(std::move(columns)), path_(path), options_(std::move(options)) {
  if (columns_.empty()) throw std::invalid_argument("recorder needs at least one column");
  row_.assign(columns_.size(), 0.0);
  max_row_chars_ = columns_.size() * kMaxValueChars + 1;
  std::string header;
  for (std::size_t c = 0; c < columns_.size(); ++c) header += (c ? "," : "") + columns_[c];
  header += '\n';
  const std::size_t capacity = std::max(options_.buffer_bytes, 2 * max_row_chars_);
  main_.open(path, capacity, header);
  if (options_.thin_every > 1) thin_.open(options_.thin_path, capacity, header);
  last_flush_ = std::chrono::steady_clock::now();
}

Recorder::~Recorder() {
  main_.close();
  thin_.close();
}

void Recorder::beginRow() {
  in_row_ = true;
  cursor_ = 0;
}

void Recorder::push(double v) {
  if (!in_row_) return;
  if (cursor_ < row_.size()) row_[cursor_] = v;
  ++cursor_;
}

bool Recorder::endRow() {
  if (!in_row_) return false;
  in_row_ = false;
  if (cursor_ != row_.size()) {
    ++dropped_;
    return false;
  }
  if (main_.buffer.size() - main_.used < max_row_chars_ ||
      (thin_.file && thin_.buffer.size() - thin_.used < max_row_chars_)) {
    flush();
  }
  // The same characters as printf("%.9g"), without the locale and without allocating.
  char* const begin = main_.buffer.data() + main_.used;
  char* p = begin;
  char* const end = main_.buffer.data() + main_.buffer.size();
  for (std::size_t c = 0; c < row_.size(); ++c) {
    if (c) *p++ = ',';
    p = std::to_chars(p, end, row_[c], std::chars_format::general, 9).ptr;
  }
  *p++ = '\n';
  const auto n = static_cast<std::size_t>(p - begin);
  main_.used += n;
  if (thin_.file && rows_ % options_.thin_every == 0) {
    std::memcpy(thin_.buffer.data() + thin_.used, begin, n);
    thin_.used += n;
  }
  ++rows_;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() >= options_.flush_interval_s) {
    flush();
  }
  return true;
}

void Recorder::flush() {
  last_flush_ = std::chrono::steady_clock::now();
  if (main_.used == 0 && thin_.used == 0) return;
  main_.flush();
  thin_.flush();
  ++flushes_;
}

void Recorder::close() {
  const bool thin_ok = thin_.close();
  const bool main_ok = main_.close();
  if (!main_ok || !thin_ok) throw std::runtime_error("could not write all of '" + path_ + "'");
}

std::size_t Recorder::columnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return i;
  }
  return std::string::npos;
}

}  // namespace fictel::sim
