fictel_add_test(test_sim
                SOURCES arm_plant_test.cpp joint_friction_test.cpp realistic_sensing_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter
                LABELS unit sim)
# Own executable: no MuJoCo needed, and it counts allocations of the device loop.
fictel_add_test(test_haptic_device_sim
                SOURCES haptic_device_sim_test.cpp
                LIBS fictel_test_alloc_counter
                LABELS unit sim)
fictel_add_test(test_sensor_offsets SOURCES sensor_offsets_test.cpp LIBS mujoco::mujoco
                LABELS unit sim)
# The operator and patient models of the clinical scenarios (no MuJoCo for the first two).
fictel_add_test(test_operator_models
                SOURCES reactive_operator_test.cpp exercise_motion_test.cpp
                LIBS fictel_test_alloc_counter
                LABELS unit sim)
fictel_add_test(test_braced_forearm SOURCES braced_forearm_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter LABELS unit sim)
fictel_add_test(test_gel_phantom SOURCES gel_phantom_test.cpp bmode_image_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter LABELS unit sim)
# The fragile chip between two tactile domes (no MuJoCo), and the same chip in the two-arm plant.
fictel_add_test(test_chip_between_domes SOURCES chip_between_domes_test.cpp held_chip_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter LABELS unit sim)
# The silicone pad a scalpel cuts and a hand holds down (no MuJoCo), and the same pad in the plant.
fictel_add_test(test_incision_pad SOURCES incision_pad_test.cpp cut_pad_scene_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter LABELS unit sim)
