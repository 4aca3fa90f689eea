#include <cstdio>
#include <memory>
#include <stdexcept>

#include <fictel/sim/recorder.h>

namespace fictel::sim {

Recorder::Recorder(std::vector<std::string> columns, std::size_t capacity_rows)
    : columns_(std::move(columns)), capacity_(capacity_rows) {
  if (columns_.empty()) throw std::invalid_argument("recorder needs at least one column");
  data_.assign(capacity_rows * columns_.size(), 0.0);
}

void Recorder::beginRow() {
  in_row_ = true;
  overflow_ = rows_ >= capacity_;
  row_start_ = rows_ * columns_.size();
  cursor_ = row_start_;
}

void Recorder::push(double v) {
  if (!in_row_ || overflow_) return;
  if (cursor_ < row_start_ + columns_.size()) data_[cursor_] = v;
  ++cursor_;
}

bool Recorder::endRow() {
  in_row_ = false;
  if (overflow_) {
    ++dropped_;
    return true;
  }
  if (cursor_ != row_start_ + columns_.size()) return false;
  ++rows_;
  return true;
}

std::size_t Recorder::columnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return i;
  }
  return std::string::npos;
}

void Recorder::writeCsv(const std::string& path) const {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    std::fprintf(f.get(), c ? ",%s" : "%s", columns_[c].c_str());
  }
  std::fputc('\n', f.get());
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      std::fprintf(f.get(), c ? ",%.9g" : "%.9g", at(r, c));
    }
    std::fputc('\n', f.get());
  }
}

}  // namespace fictel::sim
