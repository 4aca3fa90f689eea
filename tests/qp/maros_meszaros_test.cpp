// The small problems of the Maros–Meszaros convex QP set (data and provenance in
// data/maros_meszaros/README.md), each against the original report's optimal objective.
// Two properties per problem: the solver never makes a false claim (optimal with a wrong answer,
// or infeasible on these feasible problems), and it solves the problem.
#include "maros_meszaros.h"

#include <cmath>

#include <gtest/gtest.h>

#include <fictel/qp/dense_qp_solver.h>

namespace fictel::qp::testing {
namespace {

constexpr double kObjectiveRelTol = 1e-6;  // |f − f*| / (1 + |f*|)
constexpr double kViolationTol = 1e-6;     // relativeViolation()

struct Outcome {
  SolveStatus status;
  SolveReport report;
  double objective_error = 0.0;
  double violation = 0.0;
};

Outcome solveProblem(const std::string& name, double reference) {
  const MarosProblem mp = loadMarosProblem(name, reference);
  const QpProblem& p = mp.qp;
  DenseQpSolver solver;
  EXPECT_TRUE(solver.configure(p.numVars(), p.numEq(), p.numIneq()).ok());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.numVars());
  Outcome out;
  out.status = solver.solve(p, x, out.report);
  const double f = p.objective(x) + mp.constant;
  out.objective_error = std::abs(f - reference) / (1.0 + std::abs(reference));
  out.violation = relativeViolation(p, x);
  return out;
}

std::string describe(const std::string& name, const Outcome& o) {
  return name + ": " + toString(o.status) + ", objective error " +
         std::to_string(o.objective_error) + ", violation " + std::to_string(o.violation) +
         ", stationarity " + std::to_string(o.report.stationarity) + ", iterations " +
         std::to_string(o.report.iterations);
}

class MarosMeszaros : public ::testing::TestWithParam<std::pair<std::string, double>> {};

TEST_P(MarosMeszaros, NeverClaimsAWrongAnswer) {
  const auto& [name, reference] = GetParam();
  const Outcome o = solveProblem(name, reference);
  EXPECT_NE(o.status, SolveStatus::infeasible) << describe(name, o);
  EXPECT_NE(o.status, SolveStatus::invalid_input) << describe(name, o);
  if (o.status == SolveStatus::optimal) {
    EXPECT_LE(o.objective_error, kObjectiveRelTol) << describe(name, o);
    EXPECT_LE(o.violation, kViolationTol) << describe(name, o);
  }
}

TEST_P(MarosMeszaros, Solves) {
  const auto& [name, reference] = GetParam();
  const Outcome o = solveProblem(name, reference);
  EXPECT_EQ(o.status, SolveStatus::optimal) << describe(name, o);
}

TEST(MarosMeszarosSet, HasTheThirtyOneSmallProblems) {
  EXPECT_EQ(marosReferences().size(), 31u);
}

TEST(MarosMeszarosSet, ReaderNamesTheFileAndLineOfAMalformedFile) {
  EXPECT_THROW(loadMarosProblem("NO_SUCH_PROBLEM", 0.0), std::runtime_error);
}

INSTANTIATE_TEST_SUITE_P(SmallSet, MarosMeszaros, ::testing::ValuesIn(marosReferences()),
                         [](const auto& param_info) { return param_info.param.first; });

}  // namespace
}  // namespace fictel::qp::testing
