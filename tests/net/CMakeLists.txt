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
