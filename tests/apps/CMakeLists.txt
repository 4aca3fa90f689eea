fictel_add_test(test_cli SOURCES cli_test.cpp LABELS integration TIMEOUT 600)
target_compile_definitions(test_cli PRIVATE "FICTEL_CLI=\"$<TARGET_FILE:fictel_cli>\"")
add_dependencies(test_cli fictel_cli)
fictel_add_test(test_run_outputs SOURCES run_outputs_test.cpp LABELS integration TIMEOUT 600)
target_compile_definitions(test_run_outputs PRIVATE "FICTEL_CLI=\"$<TARGET_FILE:fictel_cli>\"")
add_dependencies(test_run_outputs fictel_cli)
# Exit codes, --version, provenance and user scenario files: the binary as a script sees it.
fictel_add_test(test_cli_contract SOURCES exit_codes_test.cpp provenance_test.cpp
                scenario_file_test.cpp LABELS integration TIMEOUT 600)
target_compile_definitions(test_cli_contract PRIVATE "FICTEL_CLI=\"$<TARGET_FILE:fictel_cli>\""
                           "FICTEL_VERSION=\"${PROJECT_VERSION}\"")
add_dependencies(test_cli_contract fictel_cli)
