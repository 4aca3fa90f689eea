fictel_add_test(test_ic_closed_loop SOURCES ic_closed_loop_test.cpp LABELS integration TIMEOUT 600)
fictel_add_test(test_ma_closed_loop SOURCES ma_closed_loop_test.cpp LIBS mujoco::mujoco
                LABELS integration TIMEOUT 600)
fictel_add_test(test_teleop_delay SOURCES teleop_delay_test.cpp LIBS fictel_test_alloc_counter
                LABELS integration TIMEOUT 600)
fictel_add_test(test_held_contact SOURCES held_contact_test.cpp LIBS fictel_test_alloc_counter
                LABELS integration TIMEOUT 600)
fictel_add_test(test_ic_passivity_audit SOURCES ic_passivity_audit_test.cpp LABELS integration
                TIMEOUT 600)
fictel_add_test(test_wrench_sensing SOURCES wrench_sensing_test.cpp LABELS integration TIMEOUT 600)
fictel_add_test(test_force_control_loop SOURCES force_control_loop_test.cpp LABELS integration
                TIMEOUT 600)
fictel_add_test(test_safety_envelope_loop SOURCES safety_envelope_loop_test.cpp LABELS integration
                TIMEOUT 600)
fictel_add_test(test_rehab SOURCES rehab_test.cpp LABELS integration TIMEOUT 600)
fictel_add_test(test_ultrasound SOURCES ultrasound_test.cpp LABELS integration TIMEOUT 600)
fictel_add_test(test_bimanual_loop SOURCES bimanual_loop_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter LABELS integration TIMEOUT 600)
fictel_add_test(test_bimanual_lift SOURCES bimanual_lift_test.cpp LABELS integration TIMEOUT 600)
fictel_add_test(test_chip SOURCES chip_test.cpp LABELS integration TIMEOUT 600)
fictel_add_test(test_bimanual_teleop SOURCES bimanual_teleop_test.cpp LABELS integration TIMEOUT 600)
fictel_add_test(test_scalpel SOURCES scalpel_test.cpp LABELS integration TIMEOUT 600)
fictel_add_test(test_estop SOURCES estop_test.cpp LABELS integration TIMEOUT 600)
