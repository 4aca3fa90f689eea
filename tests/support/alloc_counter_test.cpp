// The counter itself must see both kinds of allocation, or every "does not allocate" test passes
// vacuously.
#include "alloc_counter.h"

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace fictel::testing {
namespace {

TEST(AllocationCounter, SeesOperatorNewAndEigenMalloc) {
  std::size_t by_new = 0, by_eigen = 0;
  {
    AllocationGuard guard;
    auto v = std::make_unique<std::vector<double>>(100);
    (*v)[3] = 1.0;
    by_new = guard.count() + static_cast<std::size_t>((*v)[3]) - 1;
  }
  {
    AllocationGuard guard;
    Eigen::VectorXd x = Eigen::VectorXd::Random(50);
    by_eigen = guard.count() + (x.size() == 50 ? 0 : 1);
  }
  EXPECT_GE(by_new, 2u);
  EXPECT_GE(by_eigen, 1u);
}

TEST(AllocationCounter, CountsNothingWhenDisarmed) {
  const std::size_t before = allocationCount();
  auto v = std::make_unique<std::vector<double>>(100);
  EXPECT_EQ(allocationCount(), before + ((*v).size() == 100 ? 0 : 1));
}

}  // namespace
}  // namespace fictel::testing
