// Our FIC law against the per-axis, velocity-switched form of the authors' public code, written
// here from its description (REFERENCE.md §1: per axis; divergence while sign(x̃) = −sign(ẋ) or
// |ẋ| < 1 cm/s, ẋ the robot's velocity; no hysteresis; energy-form convergence). The two agree in
// 1-D on a still target; these tests measure where they differ and what that does
// (docs/fic_law_variants.md):
// (a) switching on the robot's velocity calls "convergence" a growing error behind a moving target;
// (b) a per-axis law reaches √3·Fmax on the diagonal and dissipates on tangential motion.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <fictel/fic/fic_spring.h>

namespace fictel::fic {
namespace {

constexpr double kDt = 1e-3;
const FicProfile kReplica{500.0, 0.02, 0.06, 50.0};  // configs/gains.yaml, linear

// The per-axis law with velocity switching.
struct PerAxisVelocityFic {
  FicProfile p;
  Vec3 x_max = Vec3::Zero(), k_conv = Vec3::Zero();
  std::array<bool, 3> converging{false, false, false};
  int converging_ticks = 0;

  Vec3 update(const Vec3& e, const Vec3& robot_velocity) {
    Vec3 h;
    for (int i = 0; i < 3; ++i) {
      const double s = e[i] >= 0.0 ? 1.0 : -1.0;
      const bool diverging =
          s == -(robot_velocity[i] >= 0.0 ? 1.0 : -1.0) || std::abs(robot_velocity[i]) < 1e-2;
      if (diverging) {
        converging[i] = false;
        x_max[i] = std::abs(e[i]);
        h[i] = p.force(e[i]);
      } else {
        if (!converging[i]) {
          converging[i] = true;
          const double half = 0.5 * x_max[i];
          k_conv[i] = half > 0.0 ? p.storedEnergy(x_max[i]) / (half * half) : 0.0;
        }
        h[i] = std::clamp(s * k_conv[i] * (std::abs(e[i]) - 0.5 * x_max[i]), -p.max_force,
                          p.max_force);
      }
    }
    converging_ticks += converging[0] || converging[1] || converging[2];
    return h;
  }
};

FicSpring3 ours() {
  FicSpring3 s;
  FicSpringOptions o;
  o.sample_period = kDt;
  o.rate_deadband = 0.03;  // gains.yaml
  EXPECT_TRUE(s.configure(kReplica, o).ok());
  return s;
}

TEST(FicLawVariants, APerAxisLawReachesRootThreeFmaxOnTheDiagonal) {
  const Vec3 e = Vec3::Constant(0.1);  // 10 cm on every axis: saturated
  PerAxisVelocityFic per_axis{kReplica};
  FicSpring3 radial = ours();
  const double f_axis = per_axis.update(e, Vec3::Zero()).norm();
  const double f_ours = radial.update(e, Vec3::Zero()).norm();
  std::printf("[measured] saturated diagonal error: per-axis %.1f N, radial %.1f N (Fmax 50)\n",
              f_axis, f_ours);
  EXPECT_NEAR(f_axis, std::sqrt(3.0) * kReplica.max_force, 1e-9);
  EXPECT_LE(f_ours, kReplica.max_force * (1.0 + 1e-12));
}

TEST(FicLawVariants, APerAxisLawDissipatesOnTangentialMotion) {
  // The error turns at a constant 1.5 cm around a still target (the arm circling it, 1 Hz): a
  // radial law exchanges no energy; the per-axis law switches each axis to convergence every
  // quarter turn and absorbs energy: a drag on tangential motion.
  const double r = 0.015, w = 2.0 * M_PI;
  PerAxisVelocityFic per_axis{kReplica};
  FicSpring3 radial = ours();
  double absorbed_axis = 0.0, absorbed_ours = 0.0;
  const auto err = [&](double t) { return Vec3(r * std::cos(w * t), r * std::sin(w * t), 0.0); };
  const auto rate = [&](double t) {
    return Vec3(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
  };
  const double t_end = 5.0;
  for (int k = 0; k * kDt < t_end; ++k) {
    const double t = k * kDt;
    const Vec3 e = err(t), e1 = err(t + kDt);
    // Still target: the robot's velocity is −ė.
    absorbed_axis += per_axis.update(e, -rate(t)).dot(e1 - e);
    absorbed_ours += radial.update(e, rate(t)).dot(e1 - e);
  }
  const double per_cycle = absorbed_axis / t_end;
  std::printf(
      "[measured] 1.5 cm tangential circle at 1 Hz: per-axis law absorbs %.4f J per turn "
      "(%.0f %% of its storage %.4f J), radial %.2g J over 5 turns\n",
      per_cycle, 100.0 * per_cycle / kReplica.storedEnergy(r), kReplica.storedEnergy(r),
      absorbed_ours);
  EXPECT_GT(per_cycle, 0.1 * kReplica.storedEnergy(r));
  EXPECT_LT(std::abs(absorbed_ours), 1e-3 * kReplica.storedEnergy(r));
}

TEST(FicLawVariants, VelocitySwitchingCallsAGrowingErrorConvergence) {
  // Teleoperation's usual case: the target moves off at 5 cm/s, the arm accelerates from rest to
  // 4 cm/s (0.5 s) and follows: the error keeps growing. Once the arm moves faster than 1 cm/s
  // toward the target, the velocity rule is in convergence, with x̃_M frozen where it switched:
  // its force follows the line 2·K0·(x̃ − x̃_M/2) (the energy form's K_c) instead of the profile:
  // twice as stiff in the linear range, half as strong where the profile steepens to Fmax. The
  // error-rate rule stays in divergence and on the profile.
  PerAxisVelocityFic per_axis{kReplica};
  FicSpring3 radial = ours();
  Vec3 h_axis = Vec3::Zero(), h_ours = Vec3::Zero();
  int ours_converging = 0, ticks = 0;
  double x = 0.0, e = 0.0, axis_at_15mm = 0.0, ours_at_15mm = 0.0;
  for (int k = 0; k * kDt <= 1.5; ++k, ++ticks) {
    const double t = k * kDt;
    const double v = std::min(0.04, 0.08 * t);  // the arm's velocity
    e = 0.05 * t - x;
    h_axis = per_axis.update(Vec3(e, 0.0, 0.0), Vec3(v, 0.0, 0.0));
    h_ours = radial.update(Vec3(e, 0.0, 0.0), Vec3(0.05 - v, 0.0, 0.0));  // ė = ẋ_d − ẋ
    ours_converging += radial.converging();
    if (axis_at_15mm == 0.0 && e >= 0.015) {
      axis_at_15mm = h_axis.x();
      ours_at_15mm = h_ours.x();
    }
    x += v * kDt;
  }
  std::printf(
      "[measured] error growing behind a target moving at 5 cm/s: velocity rule in "
      "convergence %d/%d ticks; at 15 mm %.2f N vs error-rate rule %.2f N (profile %.2f N); "
      "at %.1f mm %.2f N vs %.2f N (profile %.2f N)\n",
      per_axis.converging_ticks, ticks, axis_at_15mm, ours_at_15mm, kReplica.force(0.015), 1e3 * e,
      h_axis.x(), h_ours.x(), kReplica.force(e));
  EXPECT_GT(per_axis.converging_ticks, ticks * 8 / 10);
  EXPECT_EQ(ours_converging, 0);
  EXPECT_NEAR(ours_at_15mm, kReplica.force(0.015), 0.05);
  EXPECT_NEAR(h_ours.x(), kReplica.force(e), 0.05);
  EXPECT_GT(axis_at_15mm, 1.5 * kReplica.force(0.015));  // stiffer in the linear range
  EXPECT_LT(h_axis.x(), 0.6 * kReplica.force(e));        // weaker where the profile steepens
}

}  // namespace
}  // namespace fictel::fic
