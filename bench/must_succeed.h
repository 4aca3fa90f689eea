// Benchmarks set up controllers from known-good parameters: a failed Status is a broken benchmark.
#pragma once

#include <cstdio>
#include <cstdlib>

#include <fictel/math/status.h>

namespace fictel::bench {

inline void mustSucceed(const Status& s) {
  if (!s.ok()) {
    std::fprintf(stderr, "benchmark set-up failed: %s\n", s.message().c_str());
    std::abort();
  }
}

}  // namespace fictel::bench
