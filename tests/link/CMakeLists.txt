fictel_add_test(test_link
  SOURCES
    crc32_test.cpp
    codec_test.cpp
    codec_fuzz_test.cpp
    simulated_channel_test.cpp
    freshness_monitor_test.cpp
    link_endpoint_test.cpp
    wave_receiver_test.cpp
  CORE LABELS unit)

# Own executable: it links the allocation counter, which interposes the heap functions.
fictel_add_test(test_link_alloc SOURCES allocation_test.cpp CORE LIBS fictel_test_alloc_counter LABELS unit)

# libFuzzer target for the decoder; needs Clang. Off by default:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DFICTEL_LINK_FUZZ=ON
#   cmake --build build-fuzz --target fuzz_link_codec && build-fuzz/tests/link/fuzz_link_codec
option(FICTEL_LINK_FUZZ "Build the libFuzzer target fuzz_link_codec (Clang only)" OFF)
if(FICTEL_LINK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FICTEL_LINK_FUZZ needs Clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # The codec sources are compiled into the target so that they carry the fuzzer's coverage
  # instrumentation.
  add_executable(fuzz_link_codec codec_fuzzer.cpp ${CMAKE_SOURCE_DIR}/src/link/codec.cpp
                 ${CMAKE_SOURCE_DIR}/src/link/validation.cpp ${CMAKE_SOURCE_DIR}/src/link/crc32.cpp)
  target_link_libraries(fuzz_link_codec PRIVATE fictel_headers fictel_warnings)
  target_compile_options(fuzz_link_codec PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_link_codec PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
