fictel_add_test(test_robot
                SOURCES mujoco_kinematics_test.cpp mujoco_dynamics_test.cpp
                        mujoco_arm_model_test.cpp gravity_jacobian_test.cpp mujoco_model_mismatch_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter
                LABELS unit)
