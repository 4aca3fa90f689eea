fictel_add_test(test_cli SOURCES cli_test.cpp LABELS integration TIMEOUT 600)
target_compile_definitions(test_cli PRIVATE "FICTEL_CLI=\"$<TARGET_FILE:fictel_cli>\"")
add_dependencies(test_cli fictel_cli)
