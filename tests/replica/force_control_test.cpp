// The admittance force controller on a 1-D contact: the IC's spring in series with a surface of
// random stiffness, h_e measured through a 6 Hz lag with noise (as the momentum observer gives it).
// It converges to h_d on any surface, its offset is bounded and continuous whatever the switch
// does, a lost contact moves the target no further than the envelope, and bad input never moves it.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <fictel/replica/force_control.h>

namespace fictel::replica {
namespace {

constexpr double kDt = 1e-3;
constexpr double kIcStiffness = 500.0;  // N/m: the replica's FIC K0

ForceControl makeFc(const ForceControlParams& p = {}) {
  ForceControl fc;
  EXPECT_TRUE(fc.configure(p, kDt).ok());
  return fc;
}

// z up; the surface face at z = 0; the operator's target `depth` below it. The tool exerts
// f = k_series·max(0, depth + x_a) downward on the surface; the environment's wrench on the tool
// is +f along z. The measurement lags by a first-order 40 rad/s filter, plus noise.
struct Contact {
  double k_surface = 1e4;
  double depth = 0.01;  // [m] the operator's command below the face
  double measured = 0.0;
  std::mt19937 rng{7};
  std::normal_distribution<double> noise{0.0, 0.05};
  double trueForce(double offset_down) const {
    const double k = kIcStiffness * k_surface / (kIcStiffness + k_surface);
    return k * std::max(0.0, depth + offset_down);
  }
  ForceControlInput input(double offset_z, bool on, double h_d) {
    const double f = trueForce(-offset_z);  // an offset down (negative z) presses harder
    measured += kDt * 40.0 * (f - measured);
    ForceControlInput in;
    in.enabled = on;
    in.axes = 0x04;      // z
    in.h_d_W[2] = -h_d;  // the tool pushes down on the surface with h_d
    in.h_e_W[2] = measured + noise(rng);
    return in;
  }
};

TEST(ForceControl, RejectsBadParametersByNameAndDoesNothingUnconfigured) {
  ForceControl fc;
  EXPECT_FALSE(fc.reset().ok());
  ForceControlInput in;
  in.enabled = true;
  in.axes = 0x07;
  in.h_d_W[2] = -10.0;
  EXPECT_EQ(fc.update(in).offset_W, Vec3::Zero());
  EXPECT_EQ(fc.output().status, ForceControlStatus::kNotConfigured);
  for (const char* field : {"mass_kg", "damping_ns_m", "max_force_n", "max_speed_m_s",
                            "max_offset_m", "release_time_s"}) {
    ForceControlParams p;
    double* v = std::string(field) == "mass_kg"         ? &p.mass_kg
                : std::string(field) == "damping_ns_m"  ? &p.damping_ns_m
                : std::string(field) == "max_force_n"   ? &p.max_force_n
                : std::string(field) == "max_speed_m_s" ? &p.max_speed_m_s
                : std::string(field) == "max_offset_m"  ? &p.max_offset_m
                                                        : &p.release_time_s;
    for (double bad : {0.0, -1.0, std::nan("")}) {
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
    double peak = 0.0;
    for (int k = 0; k < 6000; ++k) {
      fc.update(c.input(fc.output().offset_W.z(), true, h_d));
      if (k > 100) peak = std::max(peak, c.trueForce(-fc.output().offset_W.z()));
    }
    const double f = c.trueForce(-fc.output().offset_W.z());
    SCOPED_TRACE("k_surface " + std::to_string(c.k_surface) + ", h_d " + std::to_string(h_d));
    EXPECT_LE(peak, 1.2 * std::max(h_d, c.trueForce(0.0)) + 0.5);  // no large overshoot
    if (c.trueForce(ForceControlParams{}.max_offset_m) > 1.05 * h_d) {
      ++reachable;
      EXPECT_NEAR(f, h_d, 0.02 * h_d + 0.1);
      EXPECT_EQ(fc.output().status, ForceControlStatus::kActive);
    } else {  // a surface too soft for h_d within the envelope: pressed as far as allowed
      EXPECT_NEAR(std::abs(fc.output().offset_W.z()), ForceControlParams{}.max_offset_m, 1e-9);
      EXPECT_EQ(fc.output().status, ForceControlStatus::kSaturated);
    }
  }
  EXPECT_GE(reachable, 25);  // most draws are reachable: the test checks convergence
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
  ForceControlInput in;
  in.enabled = true;
  in.axes = 0x04;
  in.h_d_W[2] = -20.0;  // nothing to press on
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
  for (int k = 0; k < 3000; ++k) fc.update(in);
  EXPECT_LT(std::abs(fc.output().offset_W.z()), 1e-4);
  EXPECT_EQ(fc.output().status, ForceControlStatus::kOff);
}

TEST(ForceControl, NonFiniteInputStopsTrackingAndNeverMovesTheTargetUnsafely) {
  const ForceControlParams p;
  ForceControl fc = makeFc(p);
  ForceControlInput in;
  in.enabled = true;
  in.axes = 0x07;
  in.h_d_W[2] = -20.0;
  for (int k = 0; k < 200; ++k) fc.update(in);
  const double before = fc.output().offset_W.z();
  in.h_e_W[1] = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 100; ++k) {
    const ForceControlOutput& o = fc.update(in);
    ASSERT_TRUE(o.offset_W.allFinite());
    ASSERT_EQ(o.status, ForceControlStatus::kInvalidInput);
    ASSERT_LE(std::abs(o.offset_W.z()), std::abs(before) + 1e-15);  // only back towards zero
  }
  in.h_d_W[3] = 1.0;
  in.h_e_W[1] = 0.0;
  in.axes = 0x3f;
  EXPECT_TRUE(fc.update(in).torque_axes_ignored);
}

}  // namespace
}  // namespace fictel::replica
