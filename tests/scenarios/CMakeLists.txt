fictel_add_test(test_scenarios SOURCES trajectory_test.cpp LABELS unit)
