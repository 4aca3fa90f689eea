fictel_add_module(qp SOURCES qp_problem.cpp kkt_residuals.cpp hessian_factor.cpp
                  active_set_update.cpp solution_check.cpp small_problem_path.cpp
                  dense_qp_solver.cpp DEPS Eigen3::Eigen)
# GCC turns the zeroing loops (setZero, std::fill, the solver's own) into calls to memset. For the
# solver's vectors of a few entries the call costs more than the stores, and the stores of the
# library's memset are not forwarded to the scalar loads that read the entries right after:
# measured, HS21 (n = 2) 0.22 -> 0.15 us per solve, SEIKO-like (n = 14) unchanged.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(fictel_qp PRIVATE -fno-tree-loop-distribute-patterns)
endif()
# The solver never reads errno; without this GCC calls libm's sqrt (through the PLT) wherever it
# cannot prove the argument non-negative, e.g. every Cholesky pivot, instead of one sqrtsd.
# sqrt is correctly rounded either way, so the results are the same bits.
target_compile_options(fictel_qp PRIVATE -fno-math-errno)
