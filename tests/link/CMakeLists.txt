fictel_add_test(test_link
  SOURCES crc32_test.cpp codec_test.cpp codec_fuzz_test.cpp
  LABELS unit)
