fictel_add_module(master
                  SOURCES haptic_gain.cpp teleop_mapping.cpp virtual_feedback.cpp
                          operator_state_machine.cpp desired_pose_history.cpp
                          master_controller.cpp local_model_feedback.cpp
                          passivity_layer.cpp two_port_tdpa.cpp
                  DEPS fictel_math fictel_fic fictel_link Eigen3::Eigen)
