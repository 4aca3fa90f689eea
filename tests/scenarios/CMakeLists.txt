fictel_add_test(test_scenarios SOURCES trajectory_test.cpp hold_metrics_test.cpp plot_test.cpp
                                teleop_metrics_test.cpp one_gain_set_test.cpp phase_metrics_test.cpp
                                teleop_operator_test.cpp png_writer_test.cpp scenario_params_test.cpp
                                teleop_script_test.cpp
                                LABELS unit)
fictel_add_test(test_recorder SOURCES recorder_test.cpp LIBS fictel_test_alloc_counter LABELS unit)
