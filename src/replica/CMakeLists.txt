fictel_add_module(replica
                  SOURCES torque_shaper.cpp postural_pd.cpp
                          load_compensation.cpp joint_speed_guard.cpp joint_limit_guard.cpp interaction_controller.cpp
                          command_gate.cpp motion_adaptation_params.cpp motion_adaptation_static_torque.cpp
                          motion_adaptation_terms.cpp motion_adaptation.cpp motion_adaptation_ik.cpp
                          bimanual_motion_adaptation.cpp relative_cartesian.cpp bimanual_controller.cpp
                          workspace_envelope.cpp arm_controller.cpp two_port_tdpa.cpp wave_command.cpp
                          momentum_observer.cpp tool_wrench_estimator.cpp force_control.cpp
                          squeeze_control.cpp tracking_margin.cpp
                  DEPS fictel_math fictel_qp fictel_fic fictel_link Eigen3::Eigen)
