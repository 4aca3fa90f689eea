// The console's operator: a drive is a velocity of the intended handle pose, kept in the
// workspace; the engage gesture is the one the operator state machine wants.
#include <alloc_counter.h>
#include <cmath>

#include <gtest/gtest.h>

#include <fictel/console/console_operator.h>
#include <fictel/master/haptic_device.h>

namespace fictel::console {
namespace {

constexpr double kDt = 1e-3;

ConsoleInput drive(double vx, double vy, double vz, double wz = 0.0) {
  ConsoleInput in;
  in.kind = InputKind::kDrive;
  in.v = {vx, vy, vz};
  in.w = {0.0, 0.0, wz};
  return in;
}

ConsoleInput button(ConsoleButton b, bool down) {
  ConsoleInput in;
  in.kind = InputKind::kButton;
  in.button = b;
  in.on = down;
  return in;
}

TEST(ConsoleOperator, ADriveHeldForOneSecondMovesTheIntentBySpeedTimesTime) {
  ConsoleOperatorParams p;
  p.speed_linear_m_s = 0.04;
  ConsoleOperator op(p);
  op.apply(drive(0.0, 1.0, -0.5), 0.0);
  sim::OperatorIntent intent;
  for (int k = 0; k < 1000; ++k) intent = op.intent(k * kDt, kDt);
  EXPECT_NEAR(intent.pose_D.p.y(), 0.04, 1e-12);
  EXPECT_NEAR(intent.pose_D.p.z(), -0.02, 1e-12);
  EXPECT_NEAR(intent.pose_D.p.x(), 0.0, 1e-15);
  EXPECT_NEAR(intent.twist_D[1], 0.04, 1e-9);  // the damper's reference is the intent's rate
  op.apply(drive(0.0, 0.0, 0.0), 1.0);
  const sim::OperatorIntent still = op.intent(1.0, kDt);
  EXPECT_EQ(still.pose_D.p, intent.pose_D.p);
  EXPECT_EQ(still.twist_D.head<3>(), Vec3::Zero());
}

TEST(ConsoleOperator, TheIntentNeverLeavesTheWorkspaceAndStopsAtItsEdge) {
  ConsoleOperatorParams p;
  p.workspace_radius_m = 0.05;
  ConsoleOperator op(p);
  op.apply(drive(1.0, 1.0, 1.0), 0.0);
  sim::OperatorIntent intent;
  for (int k = 0; k < 5000; ++k) {
    intent = op.intent(k * kDt, kDt);
    ASSERT_LE(intent.pose_D.p.norm(), 0.05 + 1e-12);
  }
  EXPECT_NEAR(intent.pose_D.p.norm(), 0.05, 1e-9);
  EXPECT_LT(intent.twist_D.head<3>().norm(), 1e-9);  // pressed against the edge: at rest
}

TEST(ConsoleOperator, TheAngularDriveTurnsTheIntentAtItsRate) {
  ConsoleOperatorParams p;
  p.speed_angular_rad_s = 0.5;
  ConsoleOperator op(p);
  op.apply(drive(0.0, 0.0, 0.0, 1.0), 0.0);
  sim::OperatorIntent intent;
  for (int k = 0; k < 1000; ++k) intent = op.intent(k * kDt, kDt);
  const Vec3 r = math::quatLog(intent.pose_D.q);
  EXPECT_NEAR(r.z(), 0.5, 1e-9);
  EXPECT_NEAR(r.head<2>().norm(), 0.0, 1e-12);
}

TEST(ConsoleOperator, EngageClosesTheGraspThenPressesThenReturnsToTheOperatorsGrasp) {
  ConsoleOperatorParams p;
  p.engage_close_s = 0.25;
  p.engage_press_s = 0.05;
  p.initial_grasp = 0.4;
  ConsoleOperator op(p);
  op.apply(button(ConsoleButton::kEngage, true), 1.0);
  const auto at = [&](double t) { return op.intent(t, kDt); };
  EXPECT_DOUBLE_EQ(at(1.0).grasp, 1.0);
  EXPECT_EQ(at(1.0).buttons & master::kButtonEngage, 0u);  // closed first: the gesture's order
  EXPECT_EQ(at(1.2).buttons & master::kButtonEngage, 0u);
  EXPECT_NE(at(1.26).buttons & master::kButtonEngage, 0u);
  EXPECT_DOUBLE_EQ(at(1.26).grasp, 1.0);
  EXPECT_EQ(at(1.31).buttons & master::kButtonEngage, 0u);
  EXPECT_DOUBLE_EQ(at(1.31).grasp, 0.4);
}

TEST(ConsoleOperator, TheClutchIsHeldLikeAPedal) {
  ConsoleOperator op(ConsoleOperatorParams{});
  op.apply(button(ConsoleButton::kClutch, true), 0.0);
  EXPECT_NE(op.intent(0.0, kDt).buttons & master::kButtonClutch, 0u);
  EXPECT_NE(op.intent(5.0, kDt).buttons & master::kButtonClutch, 0u);
  op.apply(button(ConsoleButton::kClutch, false), 5.0);
  EXPECT_EQ(op.intent(5.0, kDt).buttons & master::kButtonClutch, 0u);
}

TEST(ConsoleOperator, OutOfRangeDrivesAreClampedAndParamsAreChecked) {
  ConsoleOperator op(ConsoleOperatorParams{});
  op.apply(drive(50.0, 0.0, 0.0), 0.0);
  sim::OperatorIntent intent;
  for (int k = 0; k < 100; ++k) intent = op.intent(k * kDt, kDt);
  EXPECT_NEAR(intent.pose_D.p.x(), ConsoleOperatorParams{}.speed_linear_m_s * 0.1, 1e-12);
  ConsoleOperatorParams bad;
  bad.speed_linear_m_s = -1.0;
  EXPECT_NE(bad.validate().find("console.operator.speed_linear_m_s"), std::string::npos);
  EXPECT_THROW(ConsoleOperator{bad}, std::invalid_argument);
}

TEST(ConsoleOperator, ApplyAndIntentAllocateNothing) {
  ConsoleOperator op(ConsoleOperatorParams{});
  fictel::testing::AllocationGuard guard;
  for (int k = 0; k < 1000; ++k) {
    op.apply(drive(0.3, -0.2, 0.1, 0.5), k * kDt);
    if (k == 500) op.apply(button(ConsoleButton::kEngage, true), k * kDt);
    (void)op.intent(k * kDt, kDt);
  }
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace fictel::console
