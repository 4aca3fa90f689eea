#include <cmath>

#include <gtest/gtest.h>

#include <fictel/sim/exercise_motion.h>

namespace fictel::sim {
namespace {

ExerciseMotion exercise(std::vector<std::pair<double, double>> effort = {}) {
  ExerciseMotion e;
  ExerciseParams p;
  p.amplitude = Vec3(0.02, 0.06, 0.01);
  p.period_s = 4.0;
  p.start_s = 1.0;
  p.effort = std::move(effort);
  EXPECT_EQ(e.configure(p, "exercise").message(), "");
  return e;
}

TEST(ExerciseMotion, StillUntilItStartsThenAClosedEllipse) {
  const ExerciseMotion e = exercise();
  EXPECT_EQ(e.at(0.5).position, Vec3::Zero());
  EXPECT_EQ(e.at(0.5).velocity, Vec3::Zero());
  EXPECT_NEAR((e.at(5.0).position - e.at(1.0).position).norm(), 0.0, 1e-12);  // one period
  EXPECT_NEAR(e.at(3.0).position.x(), 0.04, 1e-12);                           // half way: 2a₁
  EXPECT_NEAR(e.at(2.0).position.y(), 0.06, 1e-12);                           // a quarter: a₂
}

TEST(ExerciseMotion, ItsVelocityIsItsPositionsRateEvenWhileTheEffortChanges) {
  const ExerciseMotion e = exercise({{0.0, 0.0}, {2.0, 1.0}, {6.0, 1.0}, {7.0, 0.3}});
  const double h = 1e-6;
  for (double t = 1.05; t < 8.0; t += 0.37) {
    const Vec3 fd = (e.at(t + h).position - e.at(t - h).position) / (2.0 * h);
    EXPECT_NEAR((fd - e.at(t).velocity).norm(), 0.0, 1e-6) << t;
  }
}

TEST(ExerciseMotion, TheEffortScalesTheRange) {
  const ExerciseMotion full = exercise();
  const ExerciseMotion weak = exercise({{0.0, 0.3}});
  EXPECT_NEAR((weak.at(2.7).position - 0.3 * full.at(2.7).position).norm(), 0.0, 1e-12);
}

TEST(ExerciseMotion, BadRowsAreNamed) {
  ExerciseMotion e;
  ExerciseParams p;
  p.effort = {{1.0, 1.0}, {0.5, 1.0}};
  EXPECT_NE(e.configure(p, "patient.exercise").message().find("patient.exercise.effort[1][0]"),
            std::string::npos);
  p.effort = {{1.0, -1.0}};
  EXPECT_NE(e.configure(p, "patient.exercise").message().find("patient.exercise.effort[0][1]"),
            std::string::npos);
  p.effort = {};
  p.period_s = 0.0;
  EXPECT_NE(e.configure(p, "patient.exercise").message().find("patient.exercise.period_s"),
            std::string::npos);
}

}  // namespace
}  // namespace fictel::sim
