fictel_add_test(test_config SOURCES config_test.cpp gains_test.cpp config_path_test.cpp
                 config_bad_input_test.cpp declared_params_test.cpp LABELS unit)
