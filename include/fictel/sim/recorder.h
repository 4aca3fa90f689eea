// Streams named signals, one row per control cycle, to a CSV file with a header row. Memory is
// bounded and reserved at construction (recording never allocates): finished rows are formatted
// into a fixed buffer and written to the file with one write per flush, whole rows only, when the
// buffer is full, when `flush_interval_s` of wall time has passed since the last flush, and at
// close(). A process killed (even with SIGKILL) loses at most the rows since the last flush; a
// SIGKILL during a flush can cut that write at a page boundary, leaving a torn last line that
// readers drop (docs/logs.md).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace fictel::sim {

class Recorder {
 public:
  struct Options {
    std::size_t buffer_bytes = std::size_t{256} << 10;  ///< rows held between flushes
    double flush_interval_s = 0.1;                      ///< wall time between flushes, at most
    /// Also write every `thin_every`-th row (the first included) to `thin_path`, header first:
    /// a shorter copy for a figure of a long run. 0 or 1: no copy.
    std::size_t thin_every = 0;
    std::string thin_path{};
  };

  /// Creates (truncates) `path` and writes the header row. Throws std::runtime_error when the file
  /// cannot be written, std::invalid_argument without columns.
  Recorder(std::vector<std::string> columns, const std::string& path, Options options);
  Recorder(std::vector<std::string> columns, const std::string& path)
      : Recorder(std::move(columns), path, Options{}) {}
  ~Recorder();  ///< flushes and closes (errors are only reported by close())
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Starts a new row; fill it with push() in column order, then call endRow().
  void beginRow();
  void push(double v);
  template <typename Vec>
  void pushAll(const Vec& v) {
    for (int i = 0; i < static_cast<int>(v.size()); ++i) push(v[i]);
  }
  /// Completes the row and queues it for the file; returns false (and drops the row) if it had the
  /// wrong number of values.
  bool endRow();

  /// Writes the queued rows now (one write call).
  void flush();
  /// Flushes and closes the file; throws std::runtime_error if any write failed. Idempotent.
  void close();

  std::size_t rows() const { return rows_; }  ///< rows accepted
  std::size_t droppedRows() const { return dropped_; }
  std::size_t flushes() const { return flushes_; }
  std::size_t bufferCapacity() const { return main_.buffer.size() + thin_.buffer.size(); }
  bool thinned() const { return options_.thin_every > 1; }
  std::size_t columnIndex(const std::string& name) const;  ///< npos when absent
  const std::vector<std::string>& columns() const { return columns_; }
  const std::string& path() const { return path_; }

 private:
  // A file and the whole rows queued for it.
  struct Stream {
    std::FILE* file = nullptr;
    std::vector<char> buffer;
    std::size_t used = 0;
    bool failed = false;
    void open(const std::string& path, std::size_t capacity, const std::string& header);
    void write(const char* data, std::size_t n);
    void flush();
    bool close();  ///< false if any write failed
  };

  std::vector<std::string> columns_;
  std::string path_;
  Options options_;
  std::vector<double> row_;
  Stream main_, thin_;
  std::size_t cursor_ = 0, rows_ = 0, dropped_ = 0, flushes_ = 0, max_row_chars_ = 0;
  bool in_row_ = false;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace fictel::sim
