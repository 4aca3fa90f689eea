fictel_add_test(test_interaction_terms SOURCES interaction_terms_test.cpp LABELS unit)
fictel_add_test(test_interaction_controller SOURCES interaction_controller_test.cpp LABELS unit)
fictel_add_test(test_motion_adaptation SOURCES motion_adaptation_test.cpp LIBS mujoco::mujoco LABELS unit)
fictel_add_test(test_arm_controller SOURCES arm_controller_test.cpp LIBS mujoco::mujoco LABELS unit)
# Allocation counting interposes the heap functions, so it lives in its own executable.
fictel_add_test(test_motion_adaptation_alloc SOURCES motion_adaptation_alloc_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter LABELS unit)
fictel_add_test(test_workspace_envelope SOURCES workspace_envelope_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter LABELS unit property)
fictel_add_test(test_command_gate SOURCES command_gate_test.cpp command_gate_bad_input_test.cpp
                LABELS unit)
fictel_add_test(test_momentum_observer SOURCES momentum_observer_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter LABELS unit)
fictel_add_test(test_force_control SOURCES force_control_test.cpp CORE LABELS unit property)
fictel_add_test(test_bimanual_motion_adaptation SOURCES bimanual_motion_adaptation_test.cpp
                LIBS mujoco::mujoco LABELS unit property)
fictel_add_test(test_motion_adaptation_ik SOURCES motion_adaptation_ik_test.cpp
                LIBS mujoco::mujoco LABELS unit)
fictel_add_test(test_relative_cartesian SOURCES relative_cartesian_test.cpp LABELS unit property)
fictel_add_test(test_squeeze_control SOURCES squeeze_control_test.cpp
                LIBS fictel_test_alloc_counter LABELS unit property)
fictel_add_test(test_tracking_margin SOURCES tracking_margin_test.cpp LIBS mujoco::mujoco
                LABELS unit property)
