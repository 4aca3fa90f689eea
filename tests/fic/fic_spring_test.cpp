#include <cmath>
#include <iomanip>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <fictel/fic/fic_spring.h>

#include "fic_test_support.h"

namespace fictel::fic {
namespace {

constexpr double kDt = 1e-3;

FicSpring3 makeSpring(const FicProfile& p, ConvergenceForm form, double period = kDt) {
  FicSpring3 s;
  FicSpringOptions o;
  o.form = form;
  o.sample_period = period;
  EXPECT_TRUE(s.configure(p, o).ok());
  return s;
}

// The published switching rules taken literally: on re-divergence x̃_M ← |x̃| and the storage is
// reset to U(x̃_M); the paper form is not capped. Same deadband and hold compensation (discrete
// gradient over the predicted interval) as FicSpring3, so any difference comes from the rules.
struct NaiveFic {
  FicProfile p;
  ConvergenceForm form;
  bool converging = false;
  double x_m = 0.0;
  double k = 0.0;

  double potential(double r) const {  // Φ of the active law
    if (!converging) return p.storedEnergy(r);
    const double u = std::abs(r - 0.5 * x_m);
    return k * u <= p.max_force ? 0.5 * k * u * u
                                : p.max_force * u - 0.5 * p.max_force * p.max_force / k;
  }
  Vec3 update(const Vec3& e, const Vec3& e_dot) {
    const double r = e.norm();
    const double r_dot = r > 0.0 ? e.dot(e_dot) / r : 0.0;
    if (converging && r_dot >= -0.5e-3) converging = false;
    if (!converging && r_dot < -1e-3 && r > 0.0) {
      converging = true;
      x_m = r;
      k = form == ConvergenceForm::kEnergy ? p.storedEnergy(r) / (0.25 * r * r)
                                           : 2.0 * p.force(r) / r;
    } else if (!converging) {
      x_m = r;
    }
    const Vec3 e1 = e + kDt * e_dot;
    const double r1 = e1.norm();
    if (r + r1 == 0.0) return Vec3::Zero();
    const double mid = 0.5 * (r + r1);
    const double g =
        std::abs(r1 - r) > 1e-7 * (r + r1)
            ? (potential(r1) - potential(r)) / (r1 - r)
            : (potential(mid + 1e-9 * mid) - potential(mid - 1e-9 * mid)) / (2e-9 * mid);
    return g / (r + r1) * (e + e1);
  }
};

TEST(FicSpring3, ConfigureRejectsBadValuesByNameAndKeepsTheOldSetup) {
  FicSpring3 s;
  EXPECT_TRUE(s.configure(test::replicaLinear()).ok());
  FicProfile bad = test::replicaLinear();
  bad.saturation = 0.01;
  EXPECT_EQ(s.configure(bad, {}, "nlpd.linear").message(),
            "nlpd.linear.saturation (0.01) must be greater than nlpd.linear.linear_limit (0.05)");
  FicSpringOptions o;
  o.rate_deadband = -1.0;
  EXPECT_EQ(s.configure(test::replicaLinear(), o, "fic").message(),
            "fic.rate_deadband (-1) must be finite and >= 0");
  o = {};
  o.sample_period = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(s.configure(test::replicaLinear(), o).message().find("fic.sample_period"),
            std::string::npos);
  EXPECT_EQ(s.profile().saturation, test::replicaLinear().saturation);
  EXPECT_EQ(s.options().sample_period, 1e-3);
}

TEST(FicSpring3, UpdateBeforeConfigureIsAFault) {
  FicSpring3 s;
  EXPECT_EQ(s.update(Vec3(0.01, 0, 0), Vec3::Zero()), Vec3::Zero());
  EXPECT_EQ(s.faultCount(), 1u);
}

TEST(FicSpring3, ForceNeverExceedsFmax) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  for (int run = 0; run < 400; ++run) {
    const auto form = run % 4 < 2 ? ConvergenceForm::kEnergy : ConvergenceForm::kPaper;
    FicSpring3 s = makeSpring(run % 2 ? test::randomProfile(rng) : test::replicaLinear(), form);
    Vec3 e = Vec3::Zero();
    for (int k = 0; k < 2000; ++k) {
      const FicProfile& p = s.profile();
      // A random walk with random jumps; random, unrelated rates up to 10 m/s.
      e += 0.05 * p.saturation * test::draw3(n, rng);
      if (k % 97 == 0) e = 3.0 * p.saturation * test::draw3(u, rng);
      const double rate_scale = 10.0 * std::pow(10.0, 2.0 * u(rng));
      const Vec3 rate = rate_scale * test::draw3(u, rng);
      const Vec3 h = s.update(e, rate);
      ASSERT_TRUE(h.allFinite());
      ASSERT_LE(h.norm(), p.max_force * (1.0 + 1e-12));
      worst = std::max(worst, h.norm() / p.max_force);
      if (k % 500 == 0) {
        ASSERT_TRUE(s.configure(test::randomProfile(rng)).ok());  // online change
      }
    }
  }
  std::printf("[ measure ] max |h|/Fmax over random inputs: %.15g\n", worst);
}

TEST(FicSpring3, NonFiniteInputGivesZeroCountsAFaultAndKeepsTheState) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  FicSpring3 s = makeSpring(test::replicaLinear(), ConvergenceForm::kEnergy);
  std::uint64_t expected_faults = 0;
  for (int k = 0; k < 20000; ++k) {
    Vec3 e = 0.1 * test::draw3(u, rng);
    Vec3 rate = test::draw3(u, rng);
    const bool poison = k % 7 == 3;
    if (poison) {
      (k % 2 ? e : rate)(k % 3) = bad[k % 3];
      ++expected_faults;
    }
    const double stored = s.storedEnergy();
    const bool conv = s.converging();
    const Vec3 h = s.update(e, rate);
    ASSERT_TRUE(h.allFinite());
    if (poison) {
      EXPECT_EQ(h, Vec3::Zero());
      EXPECT_EQ(s.storedEnergy(), stored);
      EXPECT_EQ(s.converging(), conv);
    }
    ASSERT_TRUE(std::isfinite(s.storedEnergy()));
  }
  EXPECT_EQ(s.faultCount(), expected_faults);
}

// Diverge at rest to x̃_M along a direction, then report the first convergence force.
struct SwitchResult {
  double before;
  double after;
  bool converging;
};
SwitchResult forceAcrossSwitch(const FicProfile& p, ConvergenceForm form, double x_m) {
  FicSpring3 s = makeSpring(p, form, /*period=*/0.0);  // evaluate at the sample itself
  const Vec3 dir = Vec3(1, -2, 0.5).normalized();
  const double before = s.update(x_m * dir, Vec3::Zero()).norm();
  const Vec3 h = s.update(x_m * dir, -0.01 * dir);  // now shrinking at 1 cm/s
  return {before, h.dot(dir), s.converging()};
}

TEST(FicSpring3, PaperFormIsContinuousAtTheSwitchUnlessItsCapBinds) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int capped = 0, continuous = 0;
  for (int i = 0; i < 2000; ++i) {
    const FicProfile p = test::randomProfile(rng);
    const double x_m = 2.0 * p.saturation * u(rng) + 1e-6;
    const SwitchResult r = forceAcrossSwitch(p, ConvergenceForm::kPaper, x_m);
    ASSERT_TRUE(r.converging);
    EXPECT_NEAR(r.before, p.force(x_m), 1e-12 * p.max_force);
    const double u_m = p.storedEnergy(x_m);
    if (p.force(x_m) * x_m <= 4.0 * u_m) {
      EXPECT_NEAR(r.after, p.force(x_m), 1e-12 * p.max_force);  // h = F(x̃_M) at the switch
      ++continuous;
    } else {
      // The published slope would return F·x̃_M/4 > U: capped, the force steps down to 4U/x̃_M.
      EXPECT_NEAR(r.after, 4.0 * u_m / x_m, 1e-12 * p.max_force);
      EXPECT_LT(r.after, p.force(x_m));
      ++capped;
    }
  }
  EXPECT_GT(continuous, 100);
  EXPECT_GT(capped, 10);
  std::printf("[ measure ] paper form at the switch: continuous %d, capped %d of 2000\n",
              continuous, capped);
}

TEST(FicSpring3, EnergyFormAtTheSwitchJumpsTo2UOverXm) {
  // Energy form: the first convergence force is min(2U(x̃_M)/x̃_M, Fmax). It equals F(x̃_M) in
  // the linear range (continuous there) and in saturation when 2U/x̃_M ≥ Fmax; elsewhere it
  // jumps: down after a steep exponential (2U < F·x̃_M), up on slow saturating profiles.
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double min_ratio = 1e9, max_ratio = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const FicProfile p = i < 100 ? test::replicaLinear() : test::randomProfile(rng);
    const double x_m = 3.0 * p.saturation * u(rng) + 1e-6;
    const SwitchResult r = forceAcrossSwitch(p, ConvergenceForm::kEnergy, x_m);
    ASSERT_TRUE(r.converging);
    const double expected = std::min(2.0 * p.storedEnergy(x_m) / x_m, p.max_force);
    EXPECT_NEAR(r.after, expected, 1e-12 * p.max_force);
    if (x_m < p.linear_limit) {
      EXPECT_NEAR(r.after, r.before, 1e-12 * p.max_force);
    }
    min_ratio = std::min(min_ratio, r.after / r.before);
    max_ratio = std::max(max_ratio, r.after / r.before);
  }
  std::printf("[ measure ] energy form: force after/before switch in [%.3f, %.3f]\n", min_ratio,
              max_ratio);
}

// A unit mass released at rest at x̃_M in 1-D, target at the origin.
struct Release {
  double ke = 0.0;          // kinetic energy when the first convergence ends [J]
  double r = 0.0;           // |x̃| then [m]
  double integrator = 0.0;  // energy semi-implicit Euler dissipated until then, Σ ½|h|²T² [J]
  double r_late = 0.0;      // |x̃| after 5 s [m]
};
Release releaseFromRest(const FicProfile& p, ConvergenceForm form, double x_m) {
  FicSpring3 s = makeSpring(p, form);
  test::UnitMass3 m;
  m.x = Vec3(-x_m, 0, 0);
  Release out;
  bool started = false, done = false;
  for (int k = 0; k < 5000; ++k) {
    const Vec3 h = m.step(s, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), kDt);
    if (done) continue;
    // v_{k+1}² − v_k² = 2·h·v_{k+1}·T − |h|²T²: this integrator loses ½|h|²T² per step.
    out.integrator += 0.5 * h.squaredNorm() * kDt * kDt;
    if (s.converging()) started = true;
    if (started && !s.converging()) {
      out.ke = m.kinetic();
      out.r = m.x.norm();
      done = true;
    }
  }
  EXPECT_TRUE(done) << "never finished converging";
  out.r_late = m.x.norm();
  return out;
}

TEST(FicSpring3, EnergyFormBringsAMassReleasedAtRestToTheTargetAtRest) {
  double worst_ke = 0.0, worst_r = 0.0;
  for (const FicProfile& p : {test::replicaLinear(), test::kukaLinear(), test::replicaAngular(),
                              test::slowSaturating()}) {
    for (double frac : {0.3, 0.9, 1.02, 1.1, 1.5, 3.0}) {
      const double x_m = frac * p.saturation;
      const Release rel = releaseFromRest(p, ConvergenceForm::kEnergy, x_m);
      const double u_m = p.storedEnergy(x_m);
      EXPECT_LE(rel.ke, 1e-2 * u_m) << x_m;
      // It stops short by the distance over which the brake (the line's force at the target,
      // min(2U/x̃_M, Fmax)) absorbs what the integrator already dissipated: not the controller.
      const double brake = std::min(2.0 * u_m / x_m, p.max_force);
      EXPECT_LE(brake * rel.r, 1.2 * rel.integrator + 1e-4 * u_m) << x_m;
      EXPECT_LE(rel.r, 0.05 * x_m) << x_m;
      // The next releases finish the approach, down to the oscillation that the deadband leaves
      // undamped: peak speed below ε = 1e-3 m/s, i.e. amplitude ε/√K0 for a unit mass.
      EXPECT_LE(rel.r_late, 1e-3 * x_m + 1.5e-3 / std::sqrt(p.k0)) << x_m;
      worst_ke = std::max(worst_ke, rel.ke / u_m);
      worst_r = std::max(worst_r, rel.r / x_m);
    }
  }
  std::printf("[ measure ] release at rest: KE at target <= %.3g U, stops within %.3g x_M\n",
              worst_ke, worst_r);
}

TEST(FicSpring3, UncappedPaperFormWouldReturnMoreThanItStored) {
  // Replica-like profile, x̃_M = 52 mm, just past the steep exponential: the published paper law
  // gives a mass released at rest F·x̃_M/4 of kinetic energy by the midpoint, more than U.
  const FicProfile p = test::replicaLinear();
  const double x_m = 0.052;
  ASSERT_GT(p.force(x_m) * x_m / 4.0, 1.3 * p.storedEnergy(x_m));
  FicSpring3 s = makeSpring(p, ConvergenceForm::kPaper);
  test::UnitMass3 m;
  m.x = Vec3(-x_m, 0, 0);
  double max_ke = 0.0;
  for (int k = 0; k < 3000; ++k) {
    m.step(s, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), kDt);
    max_ke = std::max(max_ke, m.kinetic());
  }
  EXPECT_LE(max_ke, p.storedEnergy(x_m) * (1.0 + 1e-3));
  EXPECT_GT(max_ke, 0.9 * p.storedEnergy(x_m));  // capped: returns (almost) all of U, not more
}

// E = Σ h_k·(x̃_{k+1} − x̃_k) for a prescribed error path (the spring as a one-port).
template <typename Spring, typename Path>
std::pair<double, double> portEnergy(Spring& s, Path&& path, double t_end) {
  double absorbed = 0.0, min_absorbed = 0.0;
  auto [e, e_dot] = path(0.0);
  for (int k = 0; k * kDt < t_end; ++k) {
    const Vec3 h = s.update(e, e_dot);
    const auto [e_next, e_dot_next] = path((k + 1) * kDt);
    absorbed += h.dot(e_next - e);
    min_absorbed = std::min(min_absorbed, absorbed);
    e = e_next;
    e_dot = e_dot_next;
  }
  return {absorbed, min_absorbed};
}

TEST(FicSpring3, CyclingTheErrorCannotPumpEnergyOut) {
  // The error grows from 0 to r_hi, then oscillates between r_lo and r_hi at 5 Hz. Each case is a
  // band where the literal re-seeding (x̃_M ← |x̃|, storage U(x̃_M)) returns more per cycle than
  // it absorbs; FicSpring3 must not.
  struct Case {
    FicProfile p;
    ConvergenceForm form;
    double r_lo, r_hi;
  };
  for (const Case& c : {Case{test::replicaLinear(), ConvergenceForm::kPaper, 0.04, 0.06},
                        Case{test::slowSaturating(), ConvergenceForm::kEnergy, 0.0425, 0.05}}) {
    const Vec3 dir = Vec3(0.3, 1.0, -0.2).normalized();
    auto path = [&](double t) -> std::pair<Vec3, Vec3> {
      const double ramp = 0.2;  // [s] from the target out to r_hi
      if (t < ramp) return {(c.r_hi * t / ramp) * dir, (c.r_hi / ramp) * dir};
      const double w = 2.0 * M_PI * 5.0, mid = 0.5 * (c.r_hi + c.r_lo),
                   amp = 0.5 * (c.r_hi - c.r_lo);
      return {(mid + amp * std::cos(w * (t - ramp))) * dir,
              (-amp * w * std::sin(w * (t - ramp))) * dir};
    };
    const double u_hi = c.p.storedEnergy(c.r_hi);
    NaiveFic naive{c.p, c.form};
    const auto [naive_end, naive_min] = portEnergy(naive, path, 10.0);
    EXPECT_LT(naive_min, -0.2 * u_hi) << "the case no longer exposes the naive rule";
    FicSpring3 s = makeSpring(c.p, c.form);
    const auto [end, min_absorbed] = portEnergy(s, path, 10.0);
    EXPECT_GE(min_absorbed, -1e-4 * u_hi);
    EXPECT_GE(end - s.storedEnergy(), -1e-4 * u_hi);  // never holds more than it absorbed
    std::printf("[ measure ] pump band [%g, %g]: naive min E = %.3f U, FicSpring3 min E = %.3g U\n",
                c.r_lo, c.r_hi, naive_min / u_hi, min_absorbed / u_hi);
  }
}

TEST(FicSpring3, HoldCompensationRemovesTheTangentialDrift) {
  // The error rotates at constant norm: a radial law exchanges no energy in continuous time.
  const FicProfile p = test::replicaLinear();
  const double radius = 0.07, w = 4.0 * M_PI, t_end = 10.0;
  auto circle = [&](double t) -> std::pair<Vec3, Vec3> {
    return {radius * Vec3(std::cos(w * t), std::sin(w * t), 0.0),
            radius * w * Vec3(-std::sin(w * t), std::cos(w * t), 0.0)};
  };
  FicSpring3 held = makeSpring(p, ConvergenceForm::kEnergy, /*period=*/0.0);
  FicSpring3 compensated = makeSpring(p, ConvergenceForm::kEnergy);
  const double drift_held = portEnergy(held, circle, t_end).first;
  const double drift_comp = portEnergy(compensated, circle, t_end).first;
  // Plain hold: h_k·Δx̃ = −F·r·(1 − cos ωT) per step. The first step (from rest) stores nothing.
  const double predicted = -p.max_force * radius * (1.0 - std::cos(w * kDt)) * (t_end / kDt);
  EXPECT_NEAR(drift_held, predicted, 0.01 * std::abs(predicted));
  // Compensated: only the prediction's error remains (the tangent instead of the arc), O((ωT)²)
  // of the plain-hold drift.
  EXPECT_LT(std::abs(drift_comp), 1e-4 * std::abs(predicted));
  std::printf(
      "[ measure ] tangential circle, 10 s: plain hold %.4f J (%.2f U), compensated %.3g J\n",
      drift_held, drift_held / p.storedEnergy(radius), drift_comp);
}

TEST(FicSpring3, AStepPredictedToCrossTheTargetKeepsBraking) {
  // Converging fast (1.9 m/s): below x̃_M/2 the law brakes. The sample whose predicted step ends
  // beyond the target used to give the hold-interval force the crossing chord's direction, which
  // flipped the braking force into a push for that tick (−100 N → +30 N seen in 3-D).
  FicSpring3 s = makeSpring(test::replicaLinear(), ConvergenceForm::kEnergy);
  const double rate = -1.9;
  s.update(Vec3(0.04, 0.0, 0.0), Vec3::Zero());
  double last = 0.0;
  for (int k = 1; k <= 21; ++k) {
    const double e = 0.04 + rate * kDt * k;
    last = s.update(Vec3(e, 0.0, 0.0), Vec3(rate, 0.0, 0.0)).x();
    ASSERT_TRUE(s.converging());
    if (e < 0.5 * 0.04) {
      EXPECT_LE(last, 0.0) << "step " << k << ", error " << e;
    }
  }
  EXPECT_LT(last, 0.0);  // the crossing step (error 0.1 mm, predicted −1.8 mm) still brakes
}

TEST(FicSpring3, PhaseFollowsTheRadialRateWithHysteresis) {
  FicSpring3 s = makeSpring(test::replicaLinear(), ConvergenceForm::kEnergy);
  const Vec3 e(0.03, 0.01, 0.0);
  const Vec3 radial = e.normalized(), tangential = Vec3(-0.01, 0.03, 0.0).normalized();
  s.update(e, Vec3::Zero());
  EXPECT_FALSE(s.converging());                      // at rest: divergence
  s.update(e, 0.9e-3 * -radial + 0.5 * tangential);  // inside the deadband, fast tangentially
  EXPECT_FALSE(s.converging());
  s.update(e, 1.1e-3 * -radial);  // shrinking faster than ε
  EXPECT_TRUE(s.converging());
  EXPECT_EQ(s.maxError(), e.norm());
  s.update(e, 0.6e-3 * -radial);  // slower than ε but faster than ε/2: stays
  EXPECT_TRUE(s.converging());
  s.update(e, 0.4e-3 * -radial);  // slower than ε/2: divergence again
  EXPECT_FALSE(s.converging());
  EXPECT_EQ(s.deficit(), 0.0);  // the published case: nothing was over-returned
}

TEST(FicSpring3, AStorageDeficitRunsOutWithoutGoingNegative) {
  // Cycle in the slow saturating profile's pump band until a re-seed leaves a deficit, then let
  // the error creep inward inside the deadband (the divergence law stays on): the spring must not
  // return more than it holds, and ends with zero force once the storage is spent.
  const FicProfile p = test::slowSaturating();
  FicSpring3 s = makeSpring(p, ConvergenceForm::kEnergy);
  const Vec3 dir = Vec3(1.0, 0.5, -0.5).normalized();
  double r = 0.0, absorbed = 0.0;
  Vec3 e = Vec3::Zero();
  auto step = [&](double r_dot) {
    const Vec3 h = s.update(e, r_dot * dir);
    r = std::max(0.0, r + r_dot * kDt);
    absorbed += h.dot(r * dir - e);
    e = r * dir;
    return h;
  };
  for (int k = 0; k < 200; ++k) step(0.25);  // out to 0.05 m
  bool deficit_seen = false;
  for (int cycle = 0; cycle < 40 && !deficit_seen; ++cycle) {
    for (int k = 0; k < 50; ++k) step(-0.15);  // in by 7.5 mm
    for (int k = 0; k < 2 && !deficit_seen; ++k) {
      step(0.15);
      deficit_seen = s.deficit() > 0.0;
    }
    for (int k = 0; k < 48 && !deficit_seen; ++k) step(0.15);
  }
  ASSERT_TRUE(deficit_seen);
  // E and V compared at the same sample: E before the first creeping step's work, V after its
  // update.
  const double absorbed_at_start = absorbed;
  step(-0.8e-3);  // creeping inward at 0.8 mm/s < ε: the divergence law stays on
  const double held = s.storedEnergy();
  double min_stored = held, force_after = 0.0;
  bool spent = false;
  for (int k = 0; k < 200000 && r > 0.0; ++k) {
    const double absorbed_k = absorbed;
    const Vec3 h = step(-0.8e-3);
    min_stored = std::min(min_stored, s.storedEnergy());
    EXPECT_GE(absorbed_k - absorbed_at_start, -held + s.storedEnergy() - 1e-9);
    EXPECT_GE(absorbed - absorbed_at_start, -held - 1e-9);  // never more than it held
    spent = spent || s.converging();  // entered convergence with what was left
    if (spent) force_after = std::max(force_after, h.norm());
  }
  EXPECT_GE(min_stored, -1e-9 * held);
  EXPECT_TRUE(spent);
  EXPECT_LT(force_after, 1e-4 * p.max_force);  // the profile force stops when the storage does
  std::printf(
      "[ measure ] deficit run-out: held %.4g J, returned %.4g J, min storage %.3g J, force "
      "after %.3g N\n",
      held, absorbed_at_start - absorbed, min_stored, force_after);
}

TEST(FicSpring3, OnlineProfileChangeNeverRaisesTheStoredEnergy) {
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    FicSpring3 s = makeSpring(test::randomProfile(rng),
                              i % 2 ? ConvergenceForm::kEnergy : ConvergenceForm::kPaper);
    const Vec3 e = 0.2 * test::draw3(u, rng);
    s.update(e, Vec3::Zero());
    s.update(e * 0.99, -e);  // start converging
    const double before = s.storedEnergy();
    ASSERT_TRUE(s.configure(test::randomProfile(rng)).ok());
    EXPECT_EQ(s.storedEnergy(), before);  // applied at the next sample
    s.update(e * 0.99, Vec3::Zero());     // same error, at rest: the hand-over happens here
    // V = U_new(|x̃|) − d: rounding is relative to U_new(|x̃|), which may dwarf V.
    const double rounding = 4e-16 * s.profile().storedEnergy(e.norm() * 0.99);
    EXPECT_LE(s.storedEnergy(), before + rounding);
    EXPECT_GE(s.storedEnergy(), -rounding);
  }
}

TEST(FicSpring3, StiffnessBoundBoundsEveryEntryOfTheForceJacobian) {
  // What an outer loop moving the target (the FC) relies on: at any error, in either phase, a
  // small move of the target changes no force component by more than the bound times the move.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const FicProfile& p : {test::replicaLinear(), test::kukaLinear(), test::slowSaturating(),
                              FicProfile{500.0, 0.02, 0.06, 50.0}}) {
    for (int trial = 0; trial < 200; ++trial) {
      // Reach the state at rest (divergence) or after a retreat (convergence), then probe the
      // law with the same state: plain hold, zero rate, so the force is the law at the sample.
      const Vec3 e = 1.5 * p.saturation * test::draw3(u, rng);
      const bool converge = trial % 2 == 1;
      FicSpring3 s = makeSpring(p, ConvergenceForm::kEnergy, 0.0);
      s.update(1.2 * e, Vec3::Zero());
      s.update(e, converge ? Vec3(-e.normalized()) : Vec3::Zero());
      if (!converge) s.update(e, Vec3::Zero());
      ASSERT_EQ(s.converging(), converge);
      const double bound = s.stiffnessBound();
      const double h = 1e-7;
      for (int j = 0; j < 3; ++j) {
        FicSpring3 plus = s, minus = s;
        Vec3 d = Vec3::Zero();
        d[j] = h;
        // The probes keep the phase (a shrinking error in convergence, none in divergence) and
        // see the law of this state at e ± h.
        const Vec3 rate = converge ? Vec3(-e.normalized()) : Vec3::Zero();
        const Vec3 df = (plus.update(e + d, rate) - minus.update(e - d, rate)) / (2 * h);
        EXPECT_LE(df.cwiseAbs().maxCoeff(), bound * (1 + 1e-4) + 1e-6)
            << "profile k0 " << p.k0 << ", |e| " << e.norm() << ", converging " << converge;
      }
    }
  }
}

}  // namespace
}  // namespace fictel::fic
