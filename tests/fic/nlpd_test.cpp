#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include <fictel/fic/nlpd.h>
#include <fictel/math/se3.h>

#include "alloc_counter.h"
#include "fic_test_support.h"

namespace fictel::fic {
namespace {

constexpr double kDt = 1e-3;

// Published replica gains (REFERENCE.md §1): K0 100 N/m / 5 Nm/rad, D 2.5 Ns/m / 1.25 Nms/rad,
// Fmax 17.5 N, τmax 20 Nm.
NlpdParams replicaParams() {
  NlpdParams p;
  p.linear = test::replicaLinear();
  p.angular = test::replicaAngular();
  p.damping_linear = 2.5;
  p.damping_angular = 1.25;
  return p;
}

double benchmark_sink_ = 0.0;  // keeps the update loops from being optimised away

Nlpd makeNlpd(const NlpdParams& p) {
  Nlpd n;
  EXPECT_TRUE(n.configure(p).ok());
  return n;
}

TEST(Nlpd, ConfigureNamesTheBadFieldAndKeepsTheOldSetup) {
  Nlpd n = makeNlpd(replicaParams());
  NlpdParams p = replicaParams();
  p.damping_linear = -1.0;
  EXPECT_EQ(n.configure(p).message(), "nlpd.linear_damping (-1) must be >= 0");
  p = replicaParams();
  p.damping_angular = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(n.configure(p, "master.cm").message(),
            "master.cm.angular_damping (nan) must be finite");
  p = replicaParams();
  p.angular.saturation = 0.5;
  EXPECT_EQ(n.configure(p).message(),
            "nlpd.angular.saturation (0.5) must be greater than nlpd.angular.linear_limit (0.6)");
  p = replicaParams();
  p.linear.k0 = 0.0;
  EXPECT_EQ(n.configure(p).message(), "nlpd.linear.stiffness (0) must be positive");
  p = replicaParams();
  p.deadband_angular = -1e-3;
  EXPECT_NE(n.configure(p).message().find("nlpd.rate_deadband_angular"), std::string::npos);
  EXPECT_EQ(n.params().damping_linear, 2.5);
  EXPECT_EQ(n.linear().profile().k0, 100.0);
  EXPECT_EQ(n.angular().profile().saturation, 0.785);
}

TEST(Nlpd, UpdateDoesNotAllocate) {
  NlpdParams p = replicaParams();
  Nlpd n = makeNlpd(p);
  p.linear.k0 = 150.0;
  ASSERT_TRUE(n.configure(p).ok());  // an online change, applied inside the next update
  Vec6 e, rate, twist;
  const fictel::testing::AllocationGuard guard;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * kDt;
    e << 0.08 * std::cos(3 * t), 0.01, 0.0, 0.9 * std::sin(2 * t), 0.0, 0.1;
    rate << -0.24 * std::sin(3 * t), 0.0, 0.0, 1.8 * std::cos(2 * t), 0.0, 0.0;
    twist = -rate;
    if (k == 100) e(0) = std::numeric_limits<double>::quiet_NaN();  // the fault path too
    benchmark_sink_ += n.update(e, rate, twist).sum();
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_EQ(n.faultCount(), 1u);
  const std::string probe(64, 'x');  // the counter itself works
  EXPECT_GT(guard.count(), 0u);
  benchmark_sink_ += static_cast<double>(probe.size());
}

TEST(Nlpd, NonFiniteInputGivesZeroAndCountsAFault) {
  Nlpd n = makeNlpd(replicaParams());
  const Vec6 ok = Vec6::Constant(0.01);
  for (int i = 0; i < 18; ++i) {
    Vec6 e = ok, r = ok, t = ok;
    Vec6* which[3] = {&e, &r, &t};
    (*which[i % 3])(i % 6) =
        i % 2 ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(n.update(e, r, t), Vec6::Zero());
  }
  EXPECT_EQ(n.faultCount(), 18u);
  EXPECT_TRUE(n.update(ok, ok, ok).allFinite());
  Nlpd unconfigured;
  EXPECT_EQ(unconfigured.update(ok, ok, ok), Vec6::Zero());
  EXPECT_EQ(unconfigured.faultCount(), 1u);
}

TEST(Nlpd, WrenchStaysWithinFmaxAndTauMax) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NlpdParams p = replicaParams();
  double worst_f = 0.0, worst_t = 0.0;
  for (int run = 0; run < 200; ++run) {
    p.damping_linear = 50.0 * (1.0 + u(rng));  // up to 100 Ns/m: damping alone would exceed Fmax
    p.damping_angular = 5.0 * (1.0 + u(rng));
    p.form = run % 2 ? ConvergenceForm::kEnergy : ConvergenceForm::kPaper;
    Nlpd n = makeNlpd(p);
    for (int k = 0; k < 1000; ++k) {
      Vec6 e, rate, twist;
      for (int i = 0; i < 6; ++i) {
        e(i) = (i < 3 ? 0.2 : 3.0) * u(rng);
        rate(i) = 5.0 * u(rng);
        twist(i) = 3.0 * u(rng);
      }
      const Vec6 w = n.update(e, rate, twist);
      ASSERT_TRUE(w.allFinite());
      ASSERT_LE(w.head<3>().norm(), p.linear.max_force * (1.0 + 1e-12));
      ASSERT_LE(w.tail<3>().norm(), p.angular.max_force * (1.0 + 1e-12));
      worst_f = std::max(worst_f, w.head<3>().norm() / p.linear.max_force);
      worst_t = std::max(worst_t, w.tail<3>().norm() / p.angular.max_force);
    }
  }
  std::printf("[ measure ] max |f|/Fmax = %.15g, max |tau|/taumax = %.15g\n", worst_f, worst_t);
}

TEST(Nlpd, IsTheTwoSpringsPlusDampingScaledOnlyToRespectTheBound) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NlpdParams p = replicaParams();
  p.damping_linear = 20.0;
  p.damping_angular = 4.0;
  Nlpd n = makeNlpd(p);
  FicSpring3 lin, ang;
  FicSpringOptions o;
  ASSERT_TRUE(lin.configure(p.linear, o).ok());
  ASSERT_TRUE(ang.configure(p.angular, o).ok());
  int scaled = 0, exact = 0;
  for (int k = 0; k < 20000; ++k) {
    Vec6 e, rate, twist;
    for (int i = 0; i < 6; ++i) {
      e(i) = (i < 3 ? 0.1 : 1.5) * u(rng);
      rate(i) = u(rng);
      twist(i) = u(rng);
    }
    const Vec6 w = n.update(e, rate, twist);
    const Vec3 springs[2] = {lin.update(e.head<3>(), rate.head<3>()),
                             ang.update(e.tail<3>(), rate.tail<3>())};
    const double limits[2] = {p.linear.max_force, p.angular.max_force};
    const double gains[2] = {p.damping_linear, p.damping_angular};
    for (int part = 0; part < 2; ++part) {
      const Vec3 out = w.segment<3>(3 * part);
      const Vec3 damping = -gains[part] * twist.segment<3>(3 * part);
      const Vec3 unscaled = springs[part] + damping;
      if (unscaled.norm() <= limits[part]) {
        EXPECT_LT((out - unscaled).norm(), 1e-12 * limits[part]);
        ++exact;
      } else {
        // out = spring + β·damping with β ∈ [0, 1), on the bound.
        const Vec3 added = out - springs[part];
        const double beta = added.dot(damping) / damping.squaredNorm();
        EXPECT_GE(beta, -1e-12);
        EXPECT_LT(beta, 1.0);
        EXPECT_LT((added - beta * damping).norm(), 1e-9 * limits[part]);
        EXPECT_NEAR(out.norm(), limits[part], 1e-9 * limits[part]);
        ++scaled;
      }
    }
  }
  EXPECT_GT(scaled, 100);
  EXPECT_GT(exact, 100);
}

// J_r(e)⁻¹ of SO(3): dθ̃/dt = −J_r⁻¹(θ̃)·ω for θ̃ = log(R_d·Rᵀ), R_d still, ω in the world.
Mat3 rightJacobianInverse(const Vec3& e) {
  const double th = e.norm();
  Mat3 s;
  s << 0, -e.z(), e.y(), e.z(), 0, -e.x(), -e.y(), e.x(), 0;
  if (th < 1e-6) return Mat3::Identity() + 0.5 * s + (1.0 / 12.0) * s * s;
  const double c = 1.0 / (th * th) - (1.0 + std::cos(th)) / (2.0 * th * std::sin(th));
  return Mat3::Identity() + 0.5 * s + c * s * s;
}

// A free rigid body (unit mass, unit isotropic inertia: no gyroscopic torque) driven by the NLPD
// toward a still target pose, semi-implicit Euler on SE(3). Total energy = kinetic + stored.
struct BodyRun {
  double max_step_rise = 0.0;   // max_k (H_{k+1} − H_k) / H_0
  double min_dissipated = 0.0;  // min_t [E(t) − (V(t) − V(0))] / H_0 (≥ 0: passive)
  double h0 = 0.0, h_end = 0.0;
};
BodyRun runBody(Nlpd& nlpd, const math::Pose& target, math::Pose pose, Vec6 twist, int steps) {
  BodyRun out;
  double prev_h = 0.0, absorbed = 0.0, v0 = 0.0;
  for (int k = 0; k < steps; ++k) {
    const Vec6 e = math::poseError(target, pose);
    Vec6 e_rate;
    e_rate.head<3>() = -twist.head<3>();
    e_rate.tail<3>() = -rightJacobianInverse(e.tail<3>()) * twist.tail<3>();
    const Vec6 w = nlpd.update(e, e_rate, twist);
    const double h = 0.5 * twist.squaredNorm() + nlpd.storedEnergy();
    if (k == 0) {
      out.h0 = h;
      v0 = nlpd.storedEnergy();
    } else {
      out.max_step_rise = std::max(out.max_step_rise, (h - prev_h) / out.h0);
    }
    out.min_dissipated =
        std::min(out.min_dissipated, (absorbed - (nlpd.storedEnergy() - v0)) / out.h0);
    prev_h = h;
    twist += w * kDt;
    pose = math::integrateTwist(pose, twist, kDt);
    // The energy the NLPD took from the body over the step (springs and damping).
    absorbed -= w.dot(twist) * kDt;
  }
  out.h_end = prev_h;
  return out;
}

TEST(Nlpd, TotalEnergyNeverRisesWithAStillTarget) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_rise = 0.0, worst_dissipated = 0.0, worst_end = 0.0;
  for (int run = 0; run < 300; ++run) {
    NlpdParams p = replicaParams();
    if (run % 3 == 1) {  // random gains
      p.damping_linear = 0.5 + 10.0 * (1.0 + u(rng));
      p.damping_angular = 0.1 + 2.0 * (1.0 + u(rng));
    }
    p.form = run % 2 ? ConvergenceForm::kEnergy : ConvergenceForm::kPaper;
    Nlpd n = makeNlpd(p);
    const math::Pose target{Vec3(0.4, 0.0, 0.5), math::quatExp(Vec3(0.1, -0.2, 0.3))};
    math::Pose start = target;
    start.p += 0.15 * test::draw3(u, rng);
    start.q = (math::quatExp(1.5 * test::draw3(u, rng)) * target.q).normalized();
    Vec6 twist;
    twist.head<3>() = 0.5 * test::draw3(u, rng);
    twist.tail<3>() = 2.0 * test::draw3(u, rng);
    const BodyRun r = runBody(n, target, start, twist, 10000);
    // Per step the springs do exactly the work they book for the predicted step; the miss of the
    // prediction (the step the wrench itself causes, |w|·T²) leaves O(T²) per step, far below
    // 1e-6·H0, while the damping removes D·|v|²·T.
    EXPECT_LE(r.max_step_rise, 1e-6) << run;
    EXPECT_GE(r.min_dissipated, -1e-6) << run;
    EXPECT_LT(r.h_end, 0.05 * r.h0) << run;  // and it settles (unit inertia on 5 Nm/rad: slow)
    worst_rise = std::max(worst_rise, r.max_step_rise);
    worst_dissipated = std::min(worst_dissipated, r.min_dissipated);
    worst_end = std::max(worst_end, r.h_end / r.h0);
  }
  std::printf(
      "[ measure ] still target, 300 runs of 10 s: max one-step rise of KE+V = %.3g H0, "
      "min dissipated = %.3g H0, energy left after 10 s <= %.3g H0\n",
      worst_rise, worst_dissipated, worst_end);
}

}  // namespace
}  // namespace fictel::fic
