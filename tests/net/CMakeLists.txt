fictel_add_test(test_net_ring SOURCES frame_ring_test.cpp LABELS unit)
# Over the machine's loopback: real DDS participants, threads and sockets.
fictel_add_test(test_net_dds SOURCES dds_channel_test.cpp dds_config_test.cpp
                LIBS fictel_test_alloc_counter LABELS network TIMEOUT 120)
