#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <fictel/fic/fic_profile.h>

#include "fic_test_support.h"

namespace fictel::fic {
namespace {

using test::randomProfile;

std::vector<FicProfile> someProfiles(std::mt19937& rng, int n_random) {
  std::vector<FicProfile> ps = {test::replicaLinear(), test::kukaLinear(), test::replicaAngular(),
                                test::slowSaturating()};
  for (int i = 0; i < n_random; ++i) ps.push_back(randomProfile(rng));
  return ps;
}

TEST(FicProfile, ValidateAcceptsPublishedAndRandomProfiles) {
  std::mt19937 rng(11);
  for (const FicProfile& p : someProfiles(rng, 200)) EXPECT_EQ(p.validate("fic"), "");
}

TEST(FicProfile, ValidateNamesTheBadField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const FicProfile good{100.0, 0.02, 0.05, 17.5};
  struct Case {
    FicProfile p;
    const char* expected;
  };
  const std::array<Case, 10> cases = {{
      {{nan, 0.02, 0.05, 17.5}, "fic.linear.stiffness (nan) must be finite"},
      {{100.0, inf, 0.05, 17.5}, "fic.linear.linear_limit (inf) must be finite"},
      {{100.0, 0.02, -inf, 17.5}, "fic.linear.saturation (-inf) must be finite"},
      {{100.0, 0.02, 0.05, nan}, "fic.linear.max_force (nan) must be finite"},
      {{0.0, 0.02, 0.05, 17.5}, "fic.linear.stiffness (0) must be positive"},
      {{-5.0, 0.02, 0.05, 17.5}, "fic.linear.stiffness (-5) must be positive"},
      {{100.0, 0.0, 0.05, 17.5}, "fic.linear.linear_limit (0) must be positive"},
      {{100.0, 0.02, 0.01, 17.5},
       "fic.linear.saturation (0.01) must be greater than fic.linear.linear_limit (0.02)"},
      {{100.0, 0.02, 0.02, 17.5},
       "fic.linear.saturation (0.02) must be greater than fic.linear.linear_limit (0.02)"},
      {{100.0, 0.02, 0.05, 2.0},
       "fic.linear.max_force (2) must be greater than fic.linear.stiffness * "
       "fic.linear.linear_limit (2), the force at the end of the linear "
       "range"},
  }};
  EXPECT_EQ(good.validate("fic.linear"), "");
  for (const Case& c : cases) EXPECT_EQ(c.p.validate("fic.linear"), c.expected);
  // Overflowing K0·x̃0 is rejected too.
  EXPECT_NE(FicProfile({1e300, 1e10, 2e10, 1e308}).validate("p").find("p.max_force"),
            std::string::npos);
}

TEST(FicProfile, ForceIsOddBoundedAndLinearNearZero) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const FicProfile& p : someProfiles(rng, 100)) {
    for (int i = 0; i < 2000; ++i) {
      // errors from 1e-9·x̃b up to 1e3·x̃b, both signs
      const double e = std::copysign(p.saturation * std::pow(10.0, 6.0 * u(rng) - 3.0), u(rng));
      const double f = p.force(e);
      EXPECT_LE(std::abs(f), p.max_force);
      EXPECT_EQ(p.force(-e), -f);
      EXPECT_GE(f * e, 0.0);
      if (std::abs(e) < p.linear_limit) {
        EXPECT_DOUBLE_EQ(f, p.k0 * e);
      }
      if (std::abs(e) >= p.saturation) {
        EXPECT_EQ(std::abs(f), p.max_force);
      }
    }
    EXPECT_EQ(p.force(0.0), 0.0);
    EXPECT_EQ(p.force(p.saturation), p.max_force);  // Fmax attained at x̃b (renormalised)
  }
}

TEST(FicProfile, ForceIsMonotoneAndContinuous) {
  std::mt19937 rng(13);
  double worst_kink_jump = 0.0;  // over all profiles, at x̃0 and x̃b, relative to Fmax
  for (const FicProfile& p : someProfiles(rng, 100)) {
    // Fine grid over [0, 1.5·x̃b]: no step larger than the Lipschitz bound L·h.
    const int n = 200000;
    const double h = 1.5 * p.saturation / n;
    const double lipschitz = p.maxSlope();
    double prev = p.force(0.0);
    for (int i = 1; i <= n; ++i) {
      const double f = p.force(i * h);
      ASSERT_GE(f, prev) << "not monotone at " << i * h;
      ASSERT_LE(f - prev, lipschitz * h * (1.0 + 1e-9) + 1e-14 * p.max_force) << i * h;
      prev = f;
    }
    // Exactly at the seams: one ulp to the left against the seam value.
    for (double seam : {p.linear_limit, p.saturation}) {
      const double left = std::nextafter(seam, 0.0);
      const double jump = std::abs(p.force(seam) - p.force(left));
      const double allowed = lipschitz * (seam - left) + 8.0 * 2.2e-16 * p.max_force;
      EXPECT_LE(jump, allowed) << "seam " << seam;
      worst_kink_jump = std::max(worst_kink_jump, jump / p.max_force);
    }
    // The tolerance is tight enough to see the published profile's jump ΔF·exp(−20) at x̃b.
    const double published_jump = (p.max_force - p.k0 * p.linear_limit) * std::exp(-20.0);
    EXPECT_GT(published_jump, lipschitz * (p.saturation - std::nextafter(p.saturation, 0.0)) +
                                  8.0 * 2.2e-16 * p.max_force);
  }
  std::printf("[ measure ] largest jump of F at x0/xb over all profiles: %.3g * Fmax\n",
              worst_kink_jump);
}

// Composite 8-point Gauss–Legendre on [a, b] split into n panels: exact for polynomials of
// degree 15 per panel, an independent check of the closed-form energy.
template <typename Fn>
double gaussLegendre(Fn&& f, double a, double b, int n) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                              0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                              0.1012285362903763};
  const double hw = 0.5 * (b - a) / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double c = a + (2 * k + 1) * hw;
    for (int j = 0; j < 4; ++j) sum += w[j] * (f(c - hw * x[j]) + f(c + hw * x[j]));
  }
  return sum * hw;
}

TEST(FicProfile, StoredEnergyMatchesQuadrature) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (const FicProfile& p : someProfiles(rng, 100)) {
    auto f = [&](double e) { return p.force(e); };
    for (int i = 0; i < 40; ++i) {
      const double e = 2.0 * p.saturation * u(rng);
      // Split at the seams so each panel integrates a smooth function.
      double q = gaussLegendre(f, 0.0, std::min(e, p.linear_limit), 50);
      if (e > p.linear_limit) q += gaussLegendre(f, p.linear_limit, std::min(e, p.saturation), 400);
      if (e > p.saturation) q += gaussLegendre(f, p.saturation, e, 50);
      const double closed = p.storedEnergy(e);
      const double rel = std::abs(closed - q) / q;
      EXPECT_LE(rel, 1e-9) << "e=" << e;
      worst = std::max(worst, rel);
      EXPECT_EQ(p.storedEnergy(-e), closed);  // U depends on |x̃|
    }
  }
  std::printf("[ measure ] max relative error of closed-form U vs quadrature: %.3g\n", worst);
}

TEST(FicProfile, StoredEnergyIsTheAntiderivativeOfForce) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const FicProfile& p : someProfiles(rng, 50)) {
    for (int i = 0; i < 200; ++i) {
      const double e = 2.0 * p.saturation * u(rng);
      const double h = 1e-6 * p.saturation;
      if (std::abs(e - p.linear_limit) < 2 * h || std::abs(e - p.saturation) < 2 * h) continue;
      const double slope = (p.storedEnergy(e + h) - p.storedEnergy(e - h)) / (2 * h);
      EXPECT_NEAR(slope, p.force(e), 1e-5 * p.max_force) << e;
    }
  }
}

TEST(FicProfile, StiffnessIsTheSecant) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const FicProfile& p : someProfiles(rng, 50)) {
    EXPECT_EQ(p.stiffness(0.0), p.k0);
    for (int i = 0; i < 500; ++i) {
      const double e = 3.0 * p.saturation * u(rng);
      if (e == 0.0) continue;
      EXPECT_NEAR(p.stiffness(e) * e, p.force(e), 1e-12 * p.max_force);
      if (std::abs(e) < p.linear_limit) {
        EXPECT_EQ(p.stiffness(e), p.k0);
      }
      EXPECT_GT(p.stiffness(e), 0.0);
    }
    // Beyond x̃b the secant stiffness falls like Fmax/|x̃|.
    EXPECT_DOUBLE_EQ(p.stiffness(4.0 * p.saturation), p.max_force / (4.0 * p.saturation));
  }
}

TEST(FicProfile, SlopeIsTheDerivativeAndMaxSlopeItsBound) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const FicProfile& p : someProfiles(rng, 50)) {
    for (int i = 0; i < 500; ++i) {
      const double e = 2.0 * p.saturation * u(rng);
      const double h = 1e-7 * p.saturation;
      const double a = std::abs(e);
      if (std::abs(a - p.linear_limit) < 2 * h || std::abs(a - p.saturation) < 2 * h) continue;
      const double fd = (p.force(a + h) - p.force(a - h)) / (2 * h);
      EXPECT_NEAR(p.slope(e), fd, 1e-5 * p.maxSlope()) << e;
      EXPECT_LE(p.slope(e), p.maxSlope() * (1 + 1e-12));
      EXPECT_GE(p.slope(e), 0.0);
    }
    EXPECT_EQ(p.slope(0.5 * p.linear_limit), p.k0);
    EXPECT_NEAR(p.slope(p.linear_limit), p.maxSlope(), 1e-9 * p.maxSlope());  // the knee
    EXPECT_EQ(p.slope(2.0 * p.saturation), 0.0);
  }
}

}  // namespace
}  // namespace fictel::fic
