// sim::Recorder streams whole rows: the file holds every row up to the last flush, always ends
// with a complete row, formats numbers exactly as printf("%.9g"), and never allocates after
// construction however long the run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/sim/recorder.h>

#include "alloc_counter.h"

namespace fictel::sim {
namespace {

namespace fs = std::filesystem;

fs::path tempFile(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "fictel_recorder_test";
  fs::create_directories(d);
  return d / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Recorder::Options options(std::size_t buffer_bytes, double flush_interval_s) {
  Recorder::Options o;
  o.buffer_bytes = buffer_bytes;
  o.flush_interval_s = flush_interval_s;
  return o;
}

std::string printfRow(const std::vector<double>& v) {
  std::string row;
  char buf[64];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, i ? ",%.9g" : "%.9g", v[i]);
    row += buf;
  }
  return row + "\n";
}

TEST(Recorder, WritesTheHeaderAndRowsAsPrintfWould) {
  const fs::path p = tempFile("format.csv");
  const std::vector<std::vector<double>> rows{
      {0.0, -0.0, 1.0, -1.5707963267948966},
      {1e-300, -1.2345678912345e-308, 1e300, 123456789.0},
      {0.001, 37.000000000001, std::numeric_limits<double>::infinity(),
       -std::numeric_limits<double>::infinity()},
      {std::numeric_limits<double>::denorm_min(), 5e-324, 2.5e-5, 1.0 / 3.0}};
  {
    Recorder rec({"a", "b", "c", "d"}, p.string());
    for (const auto& r : rows) {
      rec.beginRow();
      rec.pushAll(r);
      EXPECT_TRUE(rec.endRow());
    }
    rec.close();
    EXPECT_EQ(rec.rows(), rows.size());
  }
  std::string expected = "a,b,c,d\n";
  for (const auto& r : rows) expected += printfRow(r);
  EXPECT_EQ(slurp(p), expected);
}

TEST(Recorder, ARowWithTheWrongNumberOfValuesIsDroppedWhole) {
  const fs::path p = tempFile("drop.csv");
  Recorder rec({"a", "b"}, p.string());
  rec.beginRow();
  rec.push(1.0);
  EXPECT_FALSE(rec.endRow());
  rec.beginRow();
  rec.pushAll(std::vector<double>{1.0, 2.0, 3.0});
  EXPECT_FALSE(rec.endRow());
  rec.beginRow();
  rec.pushAll(std::vector<double>{1.0, 2.0});
  EXPECT_TRUE(rec.endRow());
  rec.close();
  EXPECT_EQ(rec.droppedRows(), 2u);
  EXPECT_EQ(slurp(p), "a,b\n1,2\n");
}

TEST(Recorder, TheFileHoldsWholeRowsUpToTheLastFlushWhileRecording) {
  const fs::path p = tempFile("stream.csv");
  Recorder rec({"t", "x", "y"}, p.string(), options(4096, 10.0));
  EXPECT_EQ(slurp(p), "t,x,y\n") << "the header is on disk at once";
  for (int k = 0; k < 20000; ++k) {
    rec.beginRow();
    rec.push(k * 1e-3);
    rec.push(std::sin(k * 1e-3));
    rec.push(-k);
    rec.endRow();
    if (k % 997 == 0) {  // a reader at any moment sees complete rows only
      const std::string text = slurp(p);
      ASSERT_FALSE(text.empty());
      EXPECT_EQ(text.back(), '\n');
    }
  }
  EXPECT_GT(rec.flushes(), 50u) << "a full buffer is flushed";
  EXPECT_EQ(rec.bufferCapacity(), 4096u) << "bounded";
  rec.close();
  const std::string text = slurp(p);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')), 20001u);
}

TEST(Recorder, RowsReachTheFileWithinTheFlushInterval) {
  const fs::path p = tempFile("interval.csv");
  Recorder rec({"t"}, p.string(), options(std::size_t{1} << 20, 0.0));
  rec.beginRow();
  rec.push(0.5);
  rec.endRow();
  EXPECT_EQ(slurp(p), "t\n0.5\n") << "with a zero interval every row is flushed at once";
}

TEST(Recorder, NeverAllocatesAfterConstructionHoweverManyRows) {
  const fs::path p = tempFile("alloc.csv");
  std::vector<std::string> cols;
  for (int i = 0; i < 60; ++i) cols.push_back("c" + std::to_string(i));
  Recorder rec(cols, p.string(), options(std::size_t{64} << 10, 0.1));
  const std::size_t capacity = rec.bufferCapacity();
  std::vector<double> row(60);
  {
    const fictel::testing::AllocationGuard guard;
    for (int k = 0; k < 50000; ++k) {  // about 30 MB through a 64 KiB buffer
      for (int i = 0; i < 60; ++i) row[static_cast<std::size_t>(i)] = k * 1e-3 + i * 0.123456789;
      rec.beginRow();
      rec.pushAll(row);
      rec.endRow();
    }
    EXPECT_EQ(guard.count(), 0u);
  }
  EXPECT_EQ(rec.bufferCapacity(), capacity);
  EXPECT_GT(rec.flushes(), 100u);
  rec.close();
  EXPECT_EQ(rec.rows(), 50000u);
}

TEST(Recorder, AnUnwritablePathIsAnError) {
  EXPECT_THROW(Recorder({"a"}, "/nonexistent-dir/x/log.csv"), std::runtime_error);
}

}  // namespace
}  // namespace fictel::sim
