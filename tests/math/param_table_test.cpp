// The declarations' checker: what a bound accepts, how it is said, and that a message names the
// field by its YAML path (vectors by index), on a struct written for the test.
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <fictel/math/param_table.h>

namespace fictel::params {
namespace {

struct Inner {
  double ratio = 0.5;
};
struct Outer {
  double gain = 1.0;
  JointVec damping = JointVec::Constant(1.0);
  bool on = true;
  std::string site = "ee";
  Inner inner;
};

template <class P, class V>
requires Describes<P, Inner>
void describeParams(P& p, V& v) {
  v(p.ratio, {"ratio", "", kOpenUnitInterval, "a ratio"});
}

template <class P, class V>
requires Describes<P, Outer>
void describeParams(P& p, V& v) {
  v(p.gain, {"gain", "1/s", kPositive, "a gain"});
  v(p.damping, {"damping", "Nms/rad", kNonNegative, "per joint"});
  v(p.on, {"on", "", {}, "a switch"});
  v(p.site, {"site", "", {}, "a frame"});
  Section s(v, "inner");
  describeParams(p.inner, v);
}

TEST(ParamBounds, ContainAndDescribe) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(kPositive.contains(1e-300));
  EXPECT_FALSE(kPositive.contains(0.0));
  EXPECT_TRUE(kNonNegative.contains(0.0));
  EXPECT_FALSE(kNonNegative.contains(-1e-300));
  EXPECT_TRUE(kFraction.contains(1.0));
  EXPECT_FALSE(kFraction.contains(0.0));
  EXPECT_FALSE(kOpenUnitInterval.contains(1.0));
  EXPECT_TRUE(kUnitInterval.contains(0.0));
  for (const Bounds& b : {kPositive, kNonNegative, kAnyFinite, kUnitInterval, kFraction}) {
    EXPECT_FALSE(b.contains(nan));
    EXPECT_FALSE(b.contains(inf));
    EXPECT_FALSE(b.contains(-inf));
  }
  EXPECT_EQ(kPositive.describe(), "positive");
  EXPECT_EQ(kNonNegative.describe(), ">= 0");
  EXPECT_EQ(kAnyFinite.describe(), "finite");
  EXPECT_EQ(kFraction.describe(), "in (0, 1]");
  EXPECT_EQ(kUnitInterval.describe(), "in [0, 1]");
  EXPECT_EQ((Bounds{1.0, kInf, false, false}).describe(), ">= 1");
  EXPECT_EQ((Bounds{-kInf, 3.0, false, true}).describe(), "< 3");
}

TEST(ParamChecker, NamesTheFirstBadFieldByItsPath) {
  Outer p;
  EXPECT_EQ(checkDeclared(p, "section"), "");
  p.gain = 0.0;
  EXPECT_EQ(checkDeclared(p, "section"), "section.gain (0) must be positive");
  p.gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(checkDeclared(p, "section"), "section.gain (nan) must be finite");
  p = {};
  p.damping[4] = -2.0;
  EXPECT_EQ(checkDeclared(p, "section"), "section.damping[4] (-2) must be >= 0");
  p = {};
  p.site.clear();
  EXPECT_EQ(checkDeclared(p, "section"), "section.site must not be empty");
  p = {};
  p.inner.ratio = 1.0;
  EXPECT_EQ(checkDeclared(p, "section"), "section.inner.ratio (1) must be in (0, 1)");
  EXPECT_EQ(checkDeclared(p, ""), "inner.ratio (1) must be in (0, 1)");
}

TEST(ParamTable, ListsEveryDeclaredFieldWithItsValue) {
  Outer p;
  p.damping[6] = 0.25;
  TableWriter t("s");
  describeParams(std::as_const(p), t);
  ASSERT_EQ(t.rows().size(), 5u);
  EXPECT_EQ(t.rows()[0].key, "s.gain");
  EXPECT_EQ(t.rows()[0].unit, "1/s");
  EXPECT_EQ(t.rows()[0].bounds, "positive");
  EXPECT_EQ(t.rows()[0].value, "1");
  EXPECT_EQ(t.rows()[1].value, "[1, 1, 1, 1, 1, 1, 0.25]");
  EXPECT_EQ(t.rows()[1].bounds, "each >= 0");
  EXPECT_EQ(t.rows()[2].value, "true");
  EXPECT_EQ(t.rows()[3].value, "ee");
  EXPECT_EQ(t.rows()[4].key, "s.inner.ratio");
}

}  // namespace
}  // namespace fictel::params
