// Seeded random QP families for the solver tests: generic feasible problems, degenerate ones and
// problems that are infeasible by construction (each with the reason it cannot have a point).
#pragma once

#include <random>
#include <string>

#include <fictel/qp/qp_problem.h>

namespace fictel::qp::testing {

enum class Family { generic, degenerate, infeasible };

struct GeneratedQp {
  QpProblem problem;
  Family family = Family::generic;
  Eigen::VectorXd x_feasible;  ///< A point satisfying every constraint (feasible families only).
  Eigen::VectorXd x_optimal;   ///< The minimiser when the construction knows it (else empty).
  std::string what;            ///< Which construction was used, for failure messages.
};

/// n ∈ [n_min, n_max] variables, at most max_rows equality + inequality rows, plus bounds.
GeneratedQp randomQp(std::mt19937& rng, Family family, int n_min = 7, int n_max = 40,
                     int max_rows = 100);

/// A random SPD Hessian MᵀM/n + αI, α log-uniform in [1e-3, 1].
Eigen::MatrixXd randomSpd(std::mt19937& rng, int n);

}  // namespace fictel::qp::testing
