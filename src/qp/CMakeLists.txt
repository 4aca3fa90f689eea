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
# The solver never reads errno; without -fno-math-errno GCC calls libm's sqrt (through the PLT)
# wherever it cannot prove the argument non-negative — every Cholesky pivot, every Givens
# rotation — instead of one sqrtsd (sqrt is correctly rounded either way: the same bits).
# Measured: DUAL1–4 −10 to −21 %, QPCBLEND and QPCBOEI2 −9 to −14 % (docs/qp.md, session 21).
# Nothing interposes the solver's functions, so with -fno-semantic-interposition the compiler may
# inline them within a file although the module is built position-independent (HS118 −1 %).
target_compile_options(fictel_qp PRIVATE -fno-math-errno -fno-semantic-interposition)
