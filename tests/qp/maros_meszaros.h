// Reader of the Maros–Meszaros problems converted into tests/qp/data/maros_meszaros/ (format in
// that folder's README.md). Rows with l = u become equalities A x = b.
#pragma once

#include <string>
#include <vector>

#include <fictel/qp/qp_problem.h>

namespace fictel::qp::testing {

struct MarosProblem {
  std::string name;
  QpProblem qp;
  double constant = 0.0;   ///< objective = qp.objective(x) + constant
  double reference = 0.0;  ///< the report's optimal objective (constant included)
};

/// Directory holding the converted problems.
std::string marosDataDir();

/// Names and reference objectives listed in reference_objectives.txt, in file order.
std::vector<std::pair<std::string, double>> marosReferences();

/// Reads `name`.txt; throws std::runtime_error naming the file and line on a malformed file.
MarosProblem loadMarosProblem(const std::string& name, double reference);

/// Largest violation of A x = b, l ≤ C x ≤ u, lb ≤ x ≤ ub, each divided by 1 + |its side|,
/// computed here and not by the solver.
double relativeViolation(const QpProblem& p, const Eigen::VectorXd& x);

}  // namespace fictel::qp::testing
