fictel_add_test(test_link
  SOURCES
    crc32_test.cpp
    codec_test.cpp
    codec_fuzz_test.cpp
    codec_bad_input_test.cpp
    simulated_channel_test.cpp
    freshness_monitor_test.cpp
    link_endpoint_test.cpp
    wave_receiver_test.cpp
    impaired_channel_test.cpp
  CORE LABELS unit)

# Own executable: it links the allocation counter, which interposes the heap functions.
fictel_add_test(test_link_alloc SOURCES allocation_test.cpp CORE LIBS fictel_test_alloc_counter LABELS unit)
# The libFuzzer target that shares codec_fuzz_body.h is fuzz/link_codec_fuzzer.cpp (FICTEL_FUZZ).
