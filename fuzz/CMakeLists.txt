# libFuzzer targets (FICTEL_FUZZ=ON, Clang only). The top-level CMakeLists instruments every module
# with coverage, ASan and UBSan in this mode; each target links libFuzzer's main on top.
#   scripts/fuzz_smoke.sh                    build into ./build-fuzz and run each a fixed count
#   build-fuzz/fuzz/fuzz_link_codec fuzz/corpus/link_codec -runs=10000000
function(fictel_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} fictel_headers fictel_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

fictel_add_fuzzer(fuzz_link_codec SOURCES link_codec_fuzzer.cpp LIBS fictel_link)
# The config targets need only config and the replica's parameter checks, not MuJoCo.
set(config_libs fictel_config fictel_replica fictel_link fictel_fic fictel_qp fictel_math yaml-cpp)
fictel_add_fuzzer(fuzz_config_load SOURCES config_load_fuzzer.cpp config_fuzz_base.cpp
                  LIBS ${config_libs})
fictel_add_fuzzer(fuzz_config_set SOURCES config_set_fuzzer.cpp config_fuzz_base.cpp
                  LIBS ${config_libs})

# Writes fuzz/corpus/link_codec (scripts/fuzz_seeds.sh); not a fuzzer itself.
add_executable(make_link_seeds make_link_seeds.cpp)
target_include_directories(make_link_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(make_link_seeds PRIVATE fictel_link fictel_headers fictel_warnings)
