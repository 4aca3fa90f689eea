fictel_add_test(test_net_ring SOURCES frame_ring_test.cpp LABELS unit)
# Over the machine's loopback: real DDS participants, threads and sockets.
fictel_add_test(test_net_dds SOURCES dds_channel_test.cpp dds_config_test.cpp
                LIBS fictel_test_alloc_counter LABELS network TIMEOUT 120)
# The two node commands as two processes over loopback, on the wall clock (37 s for the press).
fictel_add_test(test_two_nodes SOURCES two_nodes_test.cpp LIBS fictel_test_support_headers
                LABELS network TIMEOUT 300)
target_compile_definitions(test_two_nodes PRIVATE "FICTEL_CLI=\"$<TARGET_FILE:fictel_cli>\"")
add_dependencies(test_two_nodes fictel_cli)
# Two network namespaces joined by a veth pair (needs root or CAP_NET_ADMIN; else skipped).
fictel_add_test(test_two_hosts SOURCES two_hosts_test.cpp LIBS fictel_test_support_headers
                LABELS network TIMEOUT 300)
target_compile_definitions(test_two_hosts PRIVATE "FICTEL_CLI=\"$<TARGET_FILE:fictel_cli>\"")
add_dependencies(test_two_hosts fictel_cli)
# DDS Security: the secure nodes against rogue participants (tests/net/rogue_participant.cpp).
add_executable(fictel_rogue_participant rogue_participant.cpp)
target_link_libraries(fictel_rogue_participant PRIVATE fictel fictel_warnings)
fictel_add_test(test_dds_security SOURCES dds_security_test.cpp LIBS fictel_test_support_headers
                LABELS network TIMEOUT 300)
target_compile_definitions(test_dds_security PRIVATE
                           "FICTEL_CLI=\"$<TARGET_FILE:fictel_cli>\""
                           "ROGUE=\"$<TARGET_FILE:fictel_rogue_participant>\"")
add_dependencies(test_dds_security fictel_cli fictel_rogue_participant)
