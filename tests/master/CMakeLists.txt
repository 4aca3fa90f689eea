# One executable; it links the allocation counter to prove that the 1 kHz path does not allocate.
fictel_add_test(test_master
  SOURCES
    teleop_mapping_test.cpp
    virtual_feedback_test.cpp
    operator_state_machine_test.cpp
    master_controller_test.cpp
    master_loop_test.cpp
    master_link_test.cpp
    local_model_feedback_test.cpp
    passivity_layer_test.cpp
    two_port_tdpa_test.cpp
    wave_variables_test.cpp
  LIBS fictel_test_alloc_counter
  LABELS unit master)
