fictel_add_test(test_math SOURCES se3_test.cpp CORE LABELS unit)
