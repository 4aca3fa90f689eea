fictel_add_module(qp SOURCES qp_problem.cpp kkt_residuals.cpp hessian_factor.cpp
                  active_set_update.cpp solution_check.cpp dense_qp_solver.cpp DEPS Eigen3::Eigen)
