fictel_add_test(test_math SOURCES se3_test.cpp param_table_test.cpp CORE LABELS unit)
