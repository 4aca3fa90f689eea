// The admittance force controller on a 1-D contact: the IC's FIC spring (the replica's profile,
// steep past 10 N) in series with a surface of random stiffness, quasi-static, h_e measured
// through a 6 Hz lag with noise (as the momentum observer gives it), the spring's stiffness bound
// and the tool's position fed back as the replica feeds them. It converges to h_d on any surface
// at a rate set by the contact bandwidth, holds its target against the operator's motion, its
// offset is bounded and continuous whatever the switch does, a lost contact moves the target no
// further than the envelope, and bad input never moves it.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <fictel/fic/fic_profile.h>
#include <fictel/replica/force_control.h>

namespace fictel::replica {
namespace {

constexpr double kDt = 1e-3;
const fic::FicProfile kIc{500.0, 0.02, 0.06, 50.0};  // configs/gains.yaml interaction.nlpd.linear

ForceControl makeFc(const ForceControlParams& p = {}) {
  ForceControl fc;
  EXPECT_TRUE(fc.configure(p, kDt).ok());
  return fc;
}

// The FC switched on for `axes`, asking the tool to press down (−z) with `h_d` [N].
ForceControlInput pressing(std::uint8_t axes, double h_d) {
  ForceControlInput in;
  in.enabled = true;
  in.axes = axes;
  in.h_d_W[2] = -h_d;
  return in;
}

// z up; the surface face at z = 0; the operator's command `depth` below it; the target the
// command plus the FC's offset. The tool sits where the IC spring and the surface balance:
// k_surface·p = F_IC(d − p) for a target d below the face (p the tool's penetration). The
// environment's wrench on the tool is +k_surface·p along z.
struct Contact {
  double k_surface = 1e4;
  double depth = 0.01;  // [m] the operator's command below the face
  double lag_rad_s = 40.0;
  bool feed_stiffness = true;
  double measured = 0.0;
  std::mt19937 rng{7};
  std::normal_distribution<double> noise{0.0, 0.05};

  double penetration(double offset_down) const {
    const double d = depth + offset_down;
    if (d <= 0.0) return 0.0;
    double lo = 0.0, hi = d;  // k_s·p − F(d − p) rises with p
    for (int i = 0; i < 80; ++i) {
      const double p = 0.5 * (lo + hi);
      (k_surface * p > kIc.force(d - p) ? hi : lo) = p;
    }
    return 0.5 * (lo + hi);
  }
  double trueForce(double offset_down) const { return k_surface * penetration(offset_down); }
  ForceControlInput input(double offset_z, bool on, double h_d) {
    const double p = penetration(-offset_z);  // an offset down (negative z) presses harder
    measured += kDt * lag_rad_s * (k_surface * p - measured);
    const double ic_error = depth - offset_z - p;
    ForceControlInput in = pressing(0x04, h_d);  // z: the tool pushes down with h_d
    in.enabled = on;
    in.h_e_W[2] = measured + noise(rng);
    in.p_d_W[2] = -depth;
    in.tool_W[2] = p > 0.0 ? -p : -depth + offset_z;  // in free space the tool reaches the target
    if (feed_stiffness && ic_error > 0.0) {
      in.stiffness_W.setConstant(std::max(kIc.slope(ic_error), kIc.stiffness(ic_error)));
    }
    return in;
  }
};

TEST(ForceControl, RejectsBadParametersByNameAndDoesNothingUnconfigured) {
  ForceControl fc;
  EXPECT_FALSE(fc.reset().ok());
  ForceControlInput in = pressing(0x07, 10.0);
  EXPECT_EQ(fc.update(in).offset_W, Vec3::Zero());
  EXPECT_EQ(fc.output().status, ForceControlStatus::kNotConfigured);
  for (const char* field :
       {"mass_kg", "damping_ns_m", "max_force_n", "max_speed_m_s", "max_offset_m", "release_time_s",
        "release_speed_m_s", "contact_bandwidth_rad_s", "yield_window_s", "max_yield"}) {
    ForceControlParams p;
    const std::string f = field;
    double* v = f == "mass_kg"                   ? &p.mass_kg
                : f == "damping_ns_m"            ? &p.damping_ns_m
                : f == "max_force_n"             ? &p.max_force_n
                : f == "max_speed_m_s"           ? &p.max_speed_m_s
                : f == "max_offset_m"            ? &p.max_offset_m
                : f == "release_time_s"          ? &p.release_time_s
                : f == "release_speed_m_s"       ? &p.release_speed_m_s
                : f == "contact_bandwidth_rad_s" ? &p.contact_bandwidth_rad_s
                : f == "yield_window_s"          ? &p.yield_window_s
                                                 : &p.max_yield;
    for (double bad : {0.0, -1.0, std::nan(""), f == "max_yield" ? 1.0 : -2.0}) {
      *v = bad;
      const Status s = fc.configure(p, kDt, "replica.force_control");
      ASSERT_FALSE(s.ok()) << field;
      EXPECT_NE(s.message().find(std::string("replica.force_control.") + field), std::string::npos)
          << s.message();
    }
  }
}

TEST(ForceControl, ConvergesToTheDesiredForceOnAnySurface) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> log_k(std::log(200.0), std::log(1e5)), hd(2.0, 30.0),
      depth(0.0, 0.02);
  int reachable = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Contact c;
    c.k_surface = std::exp(log_k(rng));
    c.depth = depth(rng);
    const double h_d = hd(rng);
    ForceControl fc = makeFc();
    double peak = 0.0, settled_at = -1.0;
    for (int k = 0; k < 8000; ++k) {
      fc.update(c.input(fc.output().offset_W.z(), true, h_d));
      const double f = c.trueForce(-fc.output().offset_W.z());
      if (k > 100) peak = std::max(peak, f);
      if (std::abs(f - h_d) > 0.05 * h_d + 0.1)
        settled_at = -1.0;
      else if (settled_at < 0.0)
        settled_at = k * kDt;
    }
    const double f = c.trueForce(-fc.output().offset_W.z());
    SCOPED_TRACE("k_surface " + std::to_string(c.k_surface) + ", h_d " + std::to_string(h_d) +
                 ", depth " + std::to_string(c.depth) + ", peak " + std::to_string(peak) +
                 ", settled at " + std::to_string(settled_at) + " s");
    EXPECT_LE(peak, 1.2 * std::max(h_d, c.trueForce(0.0)) + 0.5);  // no large overshoot
    if (c.trueForce(ForceControlParams{}.max_offset_m) > 1.05 * h_d) {
      ++reachable;
      EXPECT_NEAR(f, h_d, 0.02 * h_d + 0.1);
      EXPECT_EQ(fc.output().status, ForceControlStatus::kActive);
      // Within 5 % for good in at most 4 s, from any start, on any surface: the loop is neither
      // left at the stiff spring's pace nor slowed to a crawl by soft tissue.
      EXPECT_GE(settled_at, 0.0);
      EXPECT_LE(settled_at, 4.0);
    } else {  // a surface too soft for h_d within the envelope: pressed as far as allowed
      EXPECT_NEAR(std::abs(fc.output().offset_W.z()), ForceControlParams{}.max_offset_m, 1e-9);
      EXPECT_EQ(fc.output().status, ForceControlStatus::kSaturated);
    }
  }
  EXPECT_GE(reachable, 25);  // most draws are reachable: the test checks convergence
}

// Peak-to-peak of the true force over the last second of a 6 s run asking h_d.
double forceRipple(Contact& c, ForceControl& fc, double h_d) {
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 6000; ++k) {
    fc.update(c.input(fc.output().offset_W.z(), true, h_d));
    if (k >= 5000) {
      const double f = c.trueForce(-fc.output().offset_W.z());
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
  }
  return hi - lo;
}

TEST(ForceControl, TheSteepSpringNeedsItsStiffnessBound) {
  // 12 N on a rigid face puts the IC spring just past its knee (20 kN/m). With the bound the FC
  // slows there and settles; without it (a fixed D = 100 N·s/m) the loop outruns the 40 rad/s
  // wrench estimate and cycles — what the closed loop showed before the bound existed.
  Contact stiff;
  stiff.k_surface = 1e6;
  stiff.depth = 0.015;  // the operator's own press: ≈ 7.5 N
  ForceControl fc = makeFc();
  EXPECT_LT(forceRipple(stiff, fc, 12.0), 0.5);
  EXPECT_GT(fc.output().damping_W.z(), 1000.0);  // k̄/ω_c with k̄ ≈ 20 kN/m near the knee
  Contact blind = stiff;
  blind.feed_stiffness = false;
  ForceControl fixed = makeFc();
  EXPECT_GT(forceRipple(blind, fixed, 12.0), 5.0);
}

TEST(ForceControl, TheYieldEstimateFindsHowFarTheSurfaceGives) {
  // Quasi-static series springs: the tool moves k_IC/(k_IC + k_s) of the target's move.
  for (double k_s : {300.0, 2000.0, 1e6}) {
    Contact c;
    c.k_surface = k_s;
    c.depth = 0.005;
    ForceControl fc = makeFc();
    double expected = 0.0;
    for (int k = 0; k < 3000; ++k) {
      const double offset = fc.output().offset_W.z();
      fc.update(c.input(offset, true, 40.0));  // far: the target keeps moving
      const double h = 1e-6, pen = c.penetration(-offset);
      expected = (c.penetration(-offset + h) - pen) / h;
      if (fc.output().status == ForceControlStatus::kSaturated) break;
    }
    SCOPED_TRACE("k_s " + std::to_string(k_s));
    EXPECT_NEAR(fc.output().yield_W.z(), std::min(expected, ForceControlParams{}.max_yield), 0.1);
  }
}

TEST(ForceControl, OnATrackedAxisTheTargetHoldsAgainstTheOperatorWithinTheEnvelope) {
  const ForceControlParams p;
  ForceControl fc = makeFc(p);
  ForceControlInput in = pressing(0x04, 10.0);
  in.h_e_W[2] = 10.0;  // already pressing with h_d: the admittance has nothing to do
  in.p_d_W = {0.3, 0.1, 0.5};
  fc.update(in);
  const double target = in.p_d_W.z() + fc.output().offset_W.z();
  for (int k = 0; k < 2000; ++k) {  // the hand wanders ±2 cm along z (and 5 cm along x)
    const double t = k * kDt;
    in.p_d_W = {0.3 + 0.05 * std::sin(3 * t), 0.1, 0.5 + 0.02 * std::sin(20 * t)};
    in.v_d_W = {0.15 * std::cos(3 * t), 0.0, 0.4 * std::cos(20 * t)};
    const ForceControlOutput& o = fc.update(in);
    ASSERT_NEAR(in.p_d_W.z() + o.offset_W.z(), target, 1e-12) << k;
    ASSERT_NEAR(in.v_d_W.z() + o.velocity_W.z(), 0.0, 1e-12) << k;  // the target is still
    ASSERT_EQ(o.offset_W.x(), 0.0);  // untracked axes follow the operator
  }
  // Beyond the envelope the command drags the target: the operator can always pull away.
  in.v_d_W.setZero();
  for (int k = 0; k < 100; ++k) {
    in.p_d_W.z() = target + 0.05 + 0.001 * k;
    fc.update(in);
  }
  EXPECT_NEAR(fc.output().offset_W.z(), -p.max_offset_m, 1e-12);
  EXPECT_NEAR(in.p_d_W.z() + fc.output().offset_W.z(), target + 0.149 - p.max_offset_m, 1e-12);
  EXPECT_EQ(fc.output().status, ForceControlStatus::kSaturated);
}

TEST(ForceControl, SwitchingAtRandomInstantsKeepsTheOffsetContinuousAndBounded) {
  const ForceControlParams p;
  std::mt19937 rng(11);
  std::bernoulli_distribution flip(0.004);
  std::uniform_real_distribution<double> hd(-60.0, 60.0);  // beyond the clip on purpose
  Contact c;
  c.k_surface = 5e4;
  ForceControl fc = makeFc(p);
  bool on = false;
  double h_d = 10.0, last = 0.0, max_force = 0.0;
  for (int k = 0; k < 30000; ++k) {
    if (flip(rng)) on = !on;
    if (flip(rng)) h_d = hd(rng);
    const ForceControlOutput& o = fc.update(c.input(fc.output().offset_W.z(), on, h_d));
    ASSERT_LE(std::abs(o.offset_W.z() - last), p.max_speed_m_s * kDt + 1e-12) << k;
    ASSERT_LE(o.offset_W.cwiseAbs().maxCoeff(), p.max_offset_m + 1e-12) << k;
    ASSERT_EQ(o.offset_W.x(), 0.0);  // untracked axes never move
    last = o.offset_W.z();
    max_force = std::max(max_force, c.trueForce(-last));
  }
  // The force the FC can make is bounded by its envelope: the operator's depth + max_offset.
  EXPECT_LE(max_force, c.trueForce(p.max_offset_m) + 1e-9);
}

TEST(ForceControl, ALostContactMovesTheTargetNoFurtherThanTheEnvelope) {
  const ForceControlParams p;
  ForceControl fc = makeFc(p);
  ForceControlInput in = pressing(0x04, 20.0);  // nothing to press on
  double last = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double z = fc.update(in).offset_W.z();
    ASSERT_GE(last - z, -1e-15);                         // only down, towards h_d
    ASSERT_LE(last - z, p.max_speed_m_s * kDt + 1e-15);  // never faster than the rate bound
    last = z;
  }
  EXPECT_NEAR(last, -p.max_offset_m, 1e-12);
  EXPECT_EQ(fc.output().status, ForceControlStatus::kSaturated);
  // Switched off, the offset goes back to the operator's pose.
  in.enabled = false;
  for (int k = 0; k < 5000; ++k) {
    const double z = fc.update(in).offset_W.z();
    ASSERT_LE(z - last, p.release_speed_m_s * kDt + 1e-15);  // back no faster than release_speed
    last = z;
  }
  EXPECT_LT(std::abs(fc.output().offset_W.z()), 1e-4);
  EXPECT_EQ(fc.output().status, ForceControlStatus::kOff);
}

TEST(ForceControl, NonFiniteInputStopsTrackingAndNeverMovesTheTargetUnsafely) {
  const ForceControlParams p;
  ForceControl fc = makeFc(p);
  ForceControlInput in = pressing(0x07, 20.0);
  for (int k = 0; k < 200; ++k) fc.update(in);
  const double before = fc.output().offset_W.z();
  in.h_e_W[1] = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 100; ++k) {
    const ForceControlOutput& o = fc.update(in);
    ASSERT_TRUE(o.offset_W.allFinite());
    ASSERT_EQ(o.status, ForceControlStatus::kInvalidInput);
    ASSERT_LE(std::abs(o.offset_W.z()), std::abs(before) + 1e-15);  // only back towards zero
  }
  // A NaN in the operator's command or the tool position stops tracking the same way, and
  // leaves nothing non-finite behind for the next engagement.
  in.h_e_W[1] = 0.0;
  in.p_d_W[0] = std::numeric_limits<double>::quiet_NaN();
  in.tool_W[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fc.update(in).status, ForceControlStatus::kInvalidInput);
  in.p_d_W[0] = 0.0;
  in.tool_W[2] = 0.0;
  for (int k = 0; k < 300; ++k) {
    in.tool_W[2] = 0.5 * fc.output().offset_W.z();  // a surface that gives half the move
    const ForceControlOutput& o = fc.update(in);
    ASSERT_TRUE(o.offset_W.allFinite() && o.velocity_W.allFinite() && o.yield_W.allFinite() &&
                o.damping_W.allFinite())
        << k;
  }
  EXPECT_GT(fc.output().yield_W.z(), 0.3);  // the estimate works again
  in.h_d_W[3] = 1.0;
  in.h_e_W[1] = 0.0;
  in.axes = 0x3f;
  EXPECT_TRUE(fc.update(in).torque_axes_ignored);
}

}  // namespace
}  // namespace fictel::replica
