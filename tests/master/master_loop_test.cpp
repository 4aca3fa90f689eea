// The operator's hand, the simulated device and C_M in a closed loop, with a still intended pose:
// the loop must settle, C_M must behave as a passive element — it never returns to the handle more
// energy than it held after its first tick — and the loop's energy (handle kinetic + hand springs
// + stops + C_M's storage) must never rise, for random gains spanning the
// published range (REFERENCE.md §2: K0 100 N/m, D 2.5 N·s/m, box 0.05 m / 45°, Fmax 17.5 N,
// τmax 0.3 N·m; the operator's hand 300 N/m, 10 N·s/m).
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "master_rig.h"
#include "master_test_support.h"

namespace fictel::master {
namespace {

using link::TeleopMode;

struct LoopFigures {
  double e0 = 0.0;                 // mechanical energy at the start [J]
  double v0 = 0.0;                 // C_M storage after its first update [J]
  double max_work_out = 0.0;       // max over t of the work C_M did on the handle, negated [J]
  double max_e_mech = 0.0;         // max over t of the mechanical energy [J]
  double max_lyapunov_rise = 0.0;  // largest rise of E_mech + V_CM over one tick [J]
  double e_final = 0.0;
  double speed_final = 0.0;
};

double handPotential(const sim::OperatorHandParams& hp, const sim::OperatorIntent& intent,
                     const math::Pose& pose) {
  const Vec3 dp = intent.pose_D.p - pose.p;
  const Vec3 dr = math::quatLog(intent.pose_D.q * pose.q.conjugate());
  return 0.5 * hp.stiffness_linear * dp.squaredNorm() +
         0.5 * hp.stiffness_angular * dr.squaredNorm();
}

LoopFigures runLoop(std::mt19937_64& rng, TeleopMode mode) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  MasterParams p;
  p.initial_switches.mode = mode;
  auto& c = p.feedback.centring;
  c.linear.k0 = in(50.0, 200.0);
  c.linear.saturation = in(0.04, 0.06);
  c.linear.linear_limit = in(0.5, 0.9) * c.linear.saturation;
  c.linear.max_force = std::max(in(10.0, 20.0), 1.2 * c.linear.k0 * c.linear.linear_limit);
  c.damping_linear = in(1.0, 5.0);
  c.angular.k0 = in(0.1, 0.35);
  c.angular.saturation = in(0.6, 0.9);
  c.angular.linear_limit = in(0.5, 0.9) * c.angular.saturation;
  c.angular.max_force = std::max(in(0.2, 0.4), 1.2 * c.angular.k0 * c.angular.linear_limit);
  c.damping_angular = in(0.005, 0.02);
  p.feedback.boundary.k0 = in(200.0, 800.0);
  p.feedback.boundary.linear_limit = in(0.005, 0.01);
  p.feedback.boundary.saturation = p.feedback.boundary.linear_limit + in(0.002, 0.01);
  p.feedback.boundary.max_force =
      std::max(in(4.0, 10.0), 1.2 * p.feedback.boundary.k0 * p.feedback.boundary.linear_limit);
  test::MasterRig rig(p);
  sim::OperatorHandParams hp;
  hp.stiffness_linear = in(150.0, 600.0);
  hp.damping_linear = in(3.0, 20.0);
  hp.stiffness_angular = in(0.5, 2.0);
  hp.damping_angular = in(0.01, 0.04);
  EXPECT_EQ(rig.hand.configure(hp).message(), "");
  rig.intent.pose_D = {test::randomVector(rng, 0.05), test::randomRotation(rng, 0.4)};
  Vec6 twist0;
  twist0 << test::randomVector(rng, 0.4), test::randomVector(rng, 3.0);
  EXPECT_TRUE(rig.device.setState({test::randomVector(rng, 0.068), test::randomRotation(rng, 0.7)},
                                  twist0));

  const auto mechanical = [&] {
    return rig.device.kineticEnergy() + rig.device.stopEnergy() +
           handPotential(hp, rig.intent, rig.device.pose());
  };
  LoopFigures f;
  f.e0 = mechanical();
  double work_in = 0.0;  // work done on C_M by the handle (= −work C_M did on the handle)
  double lyapunov_prev = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const math::Pose before = rig.device.pose();
    // C_M books its storage at the sample it reads (the pose before the step).
    const double e_before = mechanical();
    rig.tick();
    const Vec6 h = rig.device.renderedWrench();
    const math::Pose after = rig.device.pose();
    const Vec3 dtheta = math::quatLog(after.q * before.q.conjugate());
    // Force and torque are held over the tick: the work is exact for this integrator.
    work_in -= h.head<3>().dot(after.p - before.p) + h.tail<3>().dot(dtheta);
    const double v_cm = rig.master.virtualFeedback().storedEnergy();
    if (k == 0) f.v0 = v_cm;
    const double e = mechanical();
    f.max_work_out = std::max(f.max_work_out, -work_in);
    f.max_e_mech = std::max(f.max_e_mech, e);
    const double lyapunov = e_before + v_cm;
    if (k > 0) f.max_lyapunov_rise = std::max(f.max_lyapunov_rise, lyapunov - lyapunov_prev);
    lyapunov_prev = lyapunov;
  }
  f.e_final = mechanical();
  f.speed_final = rig.device.twist().norm();
  return f;
}

void checkLoop(TeleopMode mode, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  double worst_work_ratio = 0.0, worst_rise = 0.0, worst_energy_ratio = 0.0;
  for (int trial = 0; trial < 25; ++trial) {
    const LoopFigures f = runLoop(rng, mode);
    // Passivity of C_M at its port: it never gives back more than it held after its first tick.
    EXPECT_LE(f.max_work_out, f.v0 + 1e-3 * (f.e0 + f.v0) + 1e-6) << "trial " << trial;
    // The mechanical energy never exceeds what was there plus what C_M could return.
    EXPECT_LE(f.max_e_mech, f.e0 + f.v0 + 1e-3 * (f.e0 + f.v0)) << "trial " << trial;
    // E_mech + V_CM (C_M's booked storage, at the same sample) never rises: every joule C_M
    // gives back was stored before, and the rest of the loop only dissipates.
    EXPECT_LE(f.max_lyapunov_rise, 1e-9) << "trial " << trial;
    // Settled: at rest at the end.
    EXPECT_LT(f.speed_final, 1e-3) << "trial " << trial;
    EXPECT_LT(f.e_final, 0.5 * f.e0 + 0.05) << "trial " << trial;
    if (f.v0 > 1e-3) worst_work_ratio = std::max(worst_work_ratio, f.max_work_out / f.v0);
    worst_rise = std::max(worst_rise, f.max_lyapunov_rise);
    worst_energy_ratio = std::max(worst_energy_ratio, f.max_e_mech / (f.e0 + f.v0));
  }
  std::printf(
      "[ figures  ] %s mode: max work returned / initial storage (V0 > 1 mJ) %.4f, max E_mech / "
      "(E0 + V0) %.4f, "
      "max one-tick rise of E_mech + V_CM %.2e J\n",
      mode == TeleopMode::kVelocity ? "velocity" : "position", worst_work_ratio, worst_energy_ratio,
      worst_rise);
}

TEST(MasterLoop, HandDeviceAndCentringSpringSettleWithoutGainingEnergy) {
  checkLoop(TeleopMode::kVelocity, 61);
}

TEST(MasterLoop, HandDeviceAndBoundarySpringSettleWithoutGainingEnergy) {
  checkLoop(TeleopMode::kPosition, 62);
}

}  // namespace
}  // namespace fictel::master
