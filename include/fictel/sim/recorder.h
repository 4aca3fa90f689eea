// Records named signals once per control cycle into memory reserved up front (the loop itself
// never allocates), then writes them as a CSV with a header row.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fictel::sim {

class Recorder {
 public:
  /// columns: header names; capacity_rows: rows reserved (recording beyond it is dropped, counted).
  Recorder(std::vector<std::string> columns, std::size_t capacity_rows);

  /// Starts a new row; fill it with push() in column order, then call endRow().
  void beginRow();
  void push(double v);
  template <typename Vec>
  void pushAll(const Vec& v) {
    for (int i = 0; i < static_cast<int>(v.size()); ++i) push(v[i]);
  }
  /// Completes the row; returns false if the row had the wrong number of values.
  bool endRow();

  std::size_t rows() const { return rows_; }
  std::size_t droppedRows() const { return dropped_; }
  std::size_t columnIndex(const std::string& name) const;  ///< npos when absent
  double at(std::size_t row, std::size_t col) const { return data_[row * columns_.size() + col]; }
  const std::vector<std::string>& columns() const { return columns_; }

  /// Writes the CSV; numbers in a fixed, locale-independent format (bit-for-bit reproducible).
  void writeCsv(const std::string& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
  std::size_t capacity_ = 0, rows_ = 0, cursor_ = 0, row_start_ = 0, dropped_ = 0;
  bool in_row_ = false, overflow_ = false;
};

}  // namespace fictel::sim
