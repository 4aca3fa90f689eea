fictel_add_test(test_config SOURCES config_test.cpp LABELS unit)
