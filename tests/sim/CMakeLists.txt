fictel_add_test(test_sim
                SOURCES arm_plant_test.cpp joint_friction_test.cpp ../robot/alloc_counter.cpp
                LIBS mujoco::mujoco
                LABELS unit sim)
