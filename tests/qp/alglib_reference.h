// ALGLIB's dense QP solver as the independent oracle of the tests and the benchmark.
#pragma once

#include <fictel/qp/qp_problem.h>

namespace fictel::qp::testing {

enum class AlglibAlgo { bleic, dense_ipm, dense_aul };

struct AlglibResult {
  int termination_type = 0;  ///< ALGLIB's code: > 0 success, −3 inconsistent constraints, ...
  Eigen::VectorXd x;
  double objective = 0.0;
};

AlglibResult solveWithAlglib(const QpProblem& problem, AlglibAlgo algo = AlglibAlgo::bleic);

}  // namespace fictel::qp::testing
