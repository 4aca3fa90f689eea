fictel_add_test(test_robot
                SOURCES mujoco_kinematics_test.cpp mujoco_dynamics_test.cpp
                        mujoco_arm_model_test.cpp gravity_jacobian_test.cpp mujoco_model_mismatch_test.cpp
                        two_arm_model_test.cpp
                LIBS mujoco::mujoco fictel_test_alloc_counter
                LABELS unit)
# models/two_pandas.xml is generated from models/panda.xml: the committed file must be current.
add_test(NAME TwoArmModel.IsGeneratedFromPanda
         COMMAND ${CMAKE_COMMAND} -DPANDA=${CMAKE_SOURCE_DIR}/models/panda.xml
                 -DOUT=${CMAKE_SOURCE_DIR}/models/two_pandas.xml -DCHECK=ON
                 -P ${CMAKE_SOURCE_DIR}/cmake/TwoArmModel.cmake)
set_tests_properties(TwoArmModel.IsGeneratedFromPanda PROPERTIES LABELS unit)
